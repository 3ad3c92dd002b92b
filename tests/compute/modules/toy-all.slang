// Module toy_all: re-exports toy/reexported.slang; makes Tags with toy/plain_file.slang's Tag.
__exported import toy.reexported;
import toy.plain_file;

Tag makeTag(int v) {
    Tag t;
    t.v = v;
    return t;
}
