// E0214: the module declaration must come first.
import lights;
module scene;
