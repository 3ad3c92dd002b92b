float x = 1.0;
/* this comment never ends
float y = 2.0;
