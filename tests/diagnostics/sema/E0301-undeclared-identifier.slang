// A use of a name nothing declares.
float brighten(float x) {
    return x * gain;
}
