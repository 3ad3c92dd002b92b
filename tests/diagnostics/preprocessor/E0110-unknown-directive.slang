// A directive name that does not exist.
#import "lights.slang"
