// Imported as "toy/plain_file.slang", "toy/plain_file" and, through toy-all.slang, toy.plain_file (no
// hyphenated file, so the name as written): one module, so Tag is one type.
struct Tag {
    int v;
};

int plainValue(int x) { return x + 1000; }
int tagValue(Tag t) { return t.v * 2; }
