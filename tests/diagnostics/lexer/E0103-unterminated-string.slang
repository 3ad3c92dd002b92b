float x = 1.0;
static const string s = "no closing quote;
