// An #include whose file is in none of the folders searched.
#include "missing-file.slang"
