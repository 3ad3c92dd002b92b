#include "TestDirectives.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>

namespace facet::run {

std::string DirectiveLocation::text() const { return file + ":" + std::to_string(line) + ":" + std::to_string(column); }

Result<uint32_t> parseDataWord(std::string_view token) {
    if (token.empty()) return makeError("empty data word");
    bool negative = token[0] == '-';
    std::string_view digits = token.substr(negative || token[0] == '+' ? 1 : 0);
    bool hex = digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X');
    bool isFloat = !hex && digits.find_first_of(".eE") != std::string_view::npos;
    if (isFloat) {
        std::string text(token);
        if (text.back() == 'f' || text.back() == 'F') text.pop_back();  // 1.5f, as shaders write it
        char* end = nullptr;
        float value = std::strtof(text.c_str(), &end);
        if (end != text.c_str() + text.size() || !std::isfinite(value))
            return makeError("'" + std::string(token) + "' is not a number");
        uint32_t bits;
        std::memcpy(&bits, &value, 4);
        return bits;
    }
    if (hex) digits.remove_prefix(2);
    uint64_t magnitude = 0;
    auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), magnitude, hex ? 16 : 10);
    if (error != std::errc() || end != digits.data() + digits.size() || digits.empty())
        return makeError("'" + std::string(token) + "' is not a number");
    if (negative ? magnitude > 0x80000000ull : magnitude > 0xFFFFFFFFull)
        return makeError("'" + std::string(token) + "' does not fit in 32 bits");
    return negative ? uint32_t(0u - uint32_t(magnitude)) : uint32_t(magnitude);
}

namespace {

/// Reads one directive's text left to right; every error it makes carries the column it stopped at.
class DirectiveReader {
public:
    DirectiveReader(std::string_view text, const DirectiveLocation& start) : m_text(text), m_start(start) {}

    DirectiveLocation here() const {
        DirectiveLocation at = m_start;
        at.column += uint32_t(m_pos);
        return at;
    }
    Error errorHere(const std::string& message) const { return makeError(here().text() + ": error: " + message); }

    void skipSpace() {
        while (m_pos < m_text.size() && std::isspace(static_cast<unsigned char>(m_text[m_pos]))) ++m_pos;
    }
    bool atEnd() {
        skipSpace();
        return m_pos >= m_text.size();
    }
    char peek() {
        skipSpace();
        return m_pos < m_text.size() ? m_text[m_pos] : '\0';
    }
    bool accept(char c) {
        if (peek() != c) return false;
        ++m_pos;
        return true;
    }
    Status expect(char c, const char* what) {
        if (accept(c)) return {};
        return errorHere(std::string("expected '") + c + "' " + what + found());
    }
    /// A word made of identifier characters; empty when the next character starts none.
    std::string_view word() {
        skipSpace();
        size_t begin = m_pos;
        while (m_pos < m_text.size() &&
               (std::isalnum(static_cast<unsigned char>(m_text[m_pos])) || m_text[m_pos] == '_'))
            ++m_pos;
        return m_text.substr(begin, m_pos - begin);
    }
    /// Returns true and consumes `keyword` when it is the next word.
    bool acceptWord(std::string_view keyword) {
        size_t saved = m_pos;
        if (word() == keyword) return true;
        m_pos = saved;
        return false;
    }
    /// A parameter path: identifiers joined by '.', with [index] suffixes ("gParams.items[1].count").
    std::string_view path() {
        skipSpace();
        size_t begin = m_pos;
        while (m_pos < m_text.size() &&
               (std::isalnum(static_cast<unsigned char>(m_text[m_pos])) || std::strchr("_.[]$", m_text[m_pos])))
            ++m_pos;
        return m_text.substr(begin, m_pos - begin);
    }
    /// A type name with generic arguments ("LightPair<PointLight, LightArray<PointLight, 4> >").
    std::string typeName() {
        skipSpace();
        std::string name(word());
        if (name.empty() || peek() != '<') return name;
        int depth = 0;
        while (m_pos < m_text.size()) {
            char c = m_text[m_pos++];
            if (c == '<') ++depth;
            if (c == '>') --depth;
            if (!std::isspace(static_cast<unsigned char>(c))) name += c;
            if (c == ',') name += ' ';
            if (depth == 0) break;
        }
        return name;
    }
    /// A data word's text: everything up to a separator.
    std::string_view token() {
        skipSpace();
        size_t begin = m_pos;
        while (m_pos < m_text.size() && !std::isspace(static_cast<unsigned char>(m_text[m_pos])) &&
               !std::strchr(",[](){}:", m_text[m_pos]))
            ++m_pos;
        return m_text.substr(begin, m_pos - begin);
    }
    std::string found() {
        if (atEnd()) return ", found the end of the line";
        return ", found '" + std::string(m_text.substr(m_pos, 12)) + "'";
    }

private:
    std::string_view m_text;
    DirectiveLocation m_start;
    size_t m_pos = 0;
};

Result<InputValue::Kind> bufferKind(std::string_view name) {
    if (name == "ubuffer") return InputValue::Kind::StorageBuffer;
    if (name == "cbuffer") return InputValue::Kind::UniformBlock;
    if (name == "uniform") return InputValue::Kind::UniformWords;
    if (name == "RWTexture2D") return InputValue::Kind::StorageTexture;
    return makeError("");
}

Status parseDataList(DirectiveReader& in, std::vector<uint32_t>& words) {
    FACET_TRY(in.expect('[', "to start the data list"));
    while (!in.accept(']')) {
        if (in.atEnd()) return in.errorHere("the data list has no closing ']'");
        in.accept(',');  // Slang's tests separate words with spaces; commas are tolerated
        if (in.peek() == ']') continue;
        DirectiveLocation at = in.here();
        std::string_view token = in.token();
        if (token.empty()) return in.errorHere("expected a data word" + in.found());
        Result<uint32_t> word = parseDataWord(token);
        if (!word.ok()) return makeError(at.text() + ": error: " + word.error().message);
        words.push_back(word.value());
    }
    return {};
}

Result<uint32_t> parseCount(DirectiveReader& in, std::string_view option) {
    DirectiveLocation at = in.here();
    std::string_view token = in.token();
    uint32_t value = 0;
    auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (token.empty() || error != std::errc() || end != token.data() + token.size())
        return makeError(at.text() + ": error: option '" + std::string(option) + "' needs a whole number, found '" +
                         std::string(token) + "'");
    return value;
}

/// `RWTexture2D(format=..., size=N, content=zero|one, mipMaps=1)`: the options Slang's tests write.
Status parseTextureOptions(DirectiveReader& in, InputValue& value) {
    FACET_TRY(in.expect('(', "after 'RWTexture2D'"));
    while (!in.accept(')')) {
        if (in.atEnd()) return in.errorHere("'RWTexture2D(' has no closing ')'");
        DirectiveLocation at = in.here();
        std::string_view option = in.word();
        if (option.empty()) return in.errorHere("expected an option of RWTexture2D" + in.found());
        FACET_TRY(in.expect('=', ("after option '" + std::string(option) + "'").c_str()));
        if (option == "size" || option == "mipMaps") {
            Result<uint32_t> n = parseCount(in, option);
            if (!n.ok()) return n.error();
            if (option == "size") value.textureSize = n.value();
            else if (n.value() != 1) return makeError(at.text() + ": error: facet-run makes textures of one mip level");
        } else if (option == "format") {
            value.textureFormat = std::string(in.word());
        } else if (option == "content") {
            std::string_view content = in.word();
            if (content != "zero" && content != "one")
                return makeError(at.text() + ": error: content must be zero or one, found '" + std::string(content) + "'");
            value.contentOne = content == "one";
        } else {
            return makeError(at.text() + ": error: unsupported option '" + std::string(option) +
                             "' of RWTexture2D (supported: format, size, content, mipMaps=1)");
        }
        if (in.atEnd()) return in.errorHere("'RWTexture2D(' has no closing ')'");
        if (in.peek() != ')') FACET_TRY(in.expect(',', "between options"));
    }
    if (value.textureSize == 0) return makeError(value.location.text() + ": error: RWTexture2D needs size=N (N > 0)");
    return {};
}

/// `ubuffer(data=[...], stride=4, count=N)` after the kind word: the options inside the parentheses.
Status parseBufferOptions(DirectiveReader& in, InputValue& value, std::string_view kindName) {
    FACET_TRY(in.expect('(', ("after '" + std::string(kindName) + "'").c_str()));
    std::optional<uint32_t> count;
    while (!in.accept(')')) {
        if (in.atEnd()) return in.errorHere("'" + std::string(kindName) + "(' has no closing ')'");
        DirectiveLocation at = in.here();
        std::string_view option = in.word();
        if (option.empty()) return in.errorHere("expected an option of " + std::string(kindName) + in.found());
        FACET_TRY(in.expect('=', ("after option '" + std::string(option) + "'").c_str()));
        if (option == "data") {
            FACET_TRY(parseDataList(in, value.words));
        } else if (option == "stride" && value.kind == InputValue::Kind::StorageBuffer) {
            Result<uint32_t> stride = parseCount(in, option);
            if (!stride.ok()) return stride.error();
            if (stride.value() == 0 || stride.value() % 4 != 0)
                return makeError(at.text() + ": error: stride " + std::to_string(stride.value()) +
                                 " is not a positive multiple of 4 bytes");
            value.stride = stride.value();
        } else if (option == "count" && value.kind == InputValue::Kind::StorageBuffer) {
            Result<uint32_t> parsed = parseCount(in, option);
            if (!parsed.ok()) return parsed.error();
            count = parsed.value();
        } else {
            return makeError(at.text() + ": error: unsupported option '" + std::string(option) + "' of " +
                             std::string(kindName) + " (supported: data" +
                             (value.kind == InputValue::Kind::StorageBuffer ? ", stride, count)" : ")"));
        }
        if (in.atEnd()) return in.errorHere("'" + std::string(kindName) + "(' has no closing ')'");
        if (in.peek() != ')') FACET_TRY(in.expect(',', "between options"));
    }
    if (count) {  // count elements: the data, then zeros
        uint64_t wanted = uint64_t(*count) * value.stride / 4;
        if (value.words.size() > wanted)
            return makeError(value.location.text() + ": error: " + std::to_string(value.words.size()) +
                             " data words do not fit in count=" + std::to_string(*count) + " elements of stride " +
                             std::to_string(value.stride));
        value.words.resize(wanted, 0);
    }
    if (value.kind == InputValue::Kind::StorageBuffer && value.words.size() * 4 % value.stride != 0)
        return makeError(value.location.text() + ": error: " + std::to_string(value.words.size()) +
                         " data words are not a whole number of " + std::to_string(value.stride) + "-byte elements");
    return {};
}

Result<InputValue> parseValue(DirectiveReader& in, uint32_t depth);

/// `{ value, value, ... }` after `new Type` or on its own.
Status parseFields(DirectiveReader& in, InputValue& object, uint32_t depth) {
    FACET_TRY(in.expect('{', "to start the fields"));
    while (!in.accept('}')) {
        if (in.atEnd()) return in.errorHere("the field list has no closing '}'");
        Result<InputValue> field = parseValue(in, depth + 1);
        if (!field.ok()) return field.error();
        object.fields.push_back(std::move(field.value()));
        if (in.atEnd()) return in.errorHere("the field list has no closing '}'");
        if (in.peek() != '}') FACET_TRY(in.expect(',', "between fields"));
    }
    return {};
}

/// One value of the object form: `[out] ubuffer(...)`, `cbuffer(...)`, `new T{...}`, `{...}` or a number.
Result<InputValue> parseValue(DirectiveReader& in, uint32_t depth) {
    if (depth > 32) return in.errorHere("values nested more than 32 deep");
    InputValue value;
    value.location = in.here();
    if (in.peek() == '{') {
        value.kind = InputValue::Kind::Object;
        FACET_TRY(parseFields(in, value, depth));
        return value;
    }
    char first = in.peek();
    if (std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' || first == '.') {
        value.kind = InputValue::Kind::UniformWords;
        std::string_view token = in.token();
        Result<uint32_t> word = parseDataWord(token);
        if (!word.ok()) return makeError(value.location.text() + ": error: " + word.error().message);
        value.words.push_back(word.value());
        return value;
    }
    bool output = in.acceptWord("out");
    value.location = in.here();
    std::string_view kindName = in.word();
    if (kindName == "new") {
        if (output) return makeError(value.location.text() + ": error: 'out' applies to a ubuffer, not to an object");
        value.kind = InputValue::Kind::Object;
        value.typeName = in.typeName();
        if (value.typeName.empty()) return in.errorHere("expected a type name after 'new'" + in.found());
        FACET_TRY(parseFields(in, value, depth));
        return value;
    }
    if (kindName.empty()) return in.errorHere("expected a value" + in.found());
    Result<InputValue::Kind> kind = bufferKind(kindName);
    if (kind.ok() && kind.value() == InputValue::Kind::StorageTexture)
        return makeError(value.location.text() + ": error: a RWTexture2D is given with the classic form only");
    if (!kind.ok())
        return makeError(value.location.text() + ": error: unsupported TEST_INPUT value '" + std::string(kindName) +
                         "' (supported: ubuffer, cbuffer, uniform, new Type{...}, {...}, numbers)");
    value.kind = kind.value();
    value.stride = value.kind == InputValue::Kind::StorageBuffer ? 4 : 0;
    if (output && value.kind != InputValue::Kind::StorageBuffer)
        return makeError(value.location.text() + ": error: only a ubuffer can be 'out'");
    value.output = output;
    FACET_TRY(parseBufferOptions(in, value, kindName));
    return value;
}

/// `ubuffer(...):out,name=X` — the classic form: a value, then flags after a colon.
Result<InputDirective> parseClassicForm(DirectiveReader& in, InputDirective directive) {
    directive.value.location = in.here();
    std::string_view kindName = in.word();
    Result<InputValue::Kind> kind = bufferKind(kindName);
    if (!kind.ok()) {
        std::string shown = kindName.empty() ? in.found().substr(2) : "'" + std::string(kindName) + "'";
        return makeError(directive.value.location.text() + ": error: unsupported TEST_INPUT kind " + shown +
                         " (supported: ubuffer, cbuffer, uniform, set NAME = ...)");
    }
    directive.value.kind = kind.value();
    directive.value.stride = directive.value.kind == InputValue::Kind::StorageBuffer ? 4 : 0;
    if (directive.value.kind == InputValue::Kind::StorageTexture) FACET_TRY(parseTextureOptions(in, directive.value));
    else FACET_TRY(parseBufferOptions(in, directive.value, kindName));
    if (in.accept(':')) {
        while (!in.atEnd()) {
            DirectiveLocation at = in.here();
            std::string_view flag = in.word();
            if (flag == "out") {
                if (directive.value.kind != InputValue::Kind::StorageBuffer)
                    return makeError(at.text() + ": error: only a ubuffer can be 'out'");
                directive.value.output = true;
            } else if (flag == "name") {
                in.accept('=');  // older tests write `name outputBuffer`
                directive.name = std::string(in.path());
                if (directive.name.empty()) return in.errorHere("expected a parameter name after 'name'" + in.found());
            } else {
                std::string shown = flag.empty() ? in.found().substr(2) : "'" + std::string(flag) + "'";
                return makeError(at.text() + ": error: unsupported TEST_INPUT flag " + shown +
                                 " (supported: out, name)");
            }
            if (!in.atEnd()) FACET_TRY(in.expect(',', "between flags"));
        }
    } else if (!in.atEnd()) {
        return in.errorHere("expected ':' before the flags" + in.found());
    }
    if (directive.name.empty())
        return makeError(directive.location.text() +
                         ": error: the input has no name=: facet-run binds inputs by parameter name only");
    return directive;
}

/// `set NAME = value`.
Result<InputDirective> parseSetForm(DirectiveReader& in, InputDirective directive) {
    directive.name = std::string(in.path());
    if (directive.name.empty()) return in.errorHere("expected a parameter name after 'set'" + in.found());
    FACET_TRY(in.expect('=', ("after 'set " + directive.name + "'").c_str()));
    Result<InputValue> value = parseValue(in, 0);
    if (!value.ok()) return value.error();
    directive.value = std::move(value.value());
    if (!in.atEnd()) return in.errorHere("unexpected text after the value" + in.found());
    return directive;
}

}  // namespace

Result<InputDirective> parseInputDirective(std::string_view text, const DirectiveLocation& location) {
    DirectiveReader in(text, location);
    InputDirective directive;
    in.skipSpace();
    directive.location = in.here();
    if (in.acceptWord("set")) return parseSetForm(in, std::move(directive));
    return parseClassicForm(in, std::move(directive));
}

namespace {

/// `globalSpecializationArg TYPE` / `entryPointSpecializationArg TYPE` (Slang's test inputs): the type, as
/// written up to the end of the line, joins the program's specialization arguments. False for other forms.
bool parseSpecializationArg(std::string_view text, TestDirectives& out) {
    auto trim = [](std::string_view t) {
        size_t b = t.find_first_not_of(" \t"), e = t.find_last_not_of(" \t");
        return b == std::string_view::npos ? std::string_view() : t.substr(b, e - b + 1);
    };
    text = trim(text);
    for (auto [word, list] : {std::pair{std::string_view("globalSpecializationArg"), &out.globalSpecializationArgs},
                              std::pair{std::string_view("entryPointSpecializationArg"), &out.entryPointSpecializationArgs},
                              std::pair{std::string_view("globalExistentialType"), &out.globalExistentialTypes},
                              std::pair{std::string_view("entryPointExistentialType"), &out.entryPointExistentialTypes}}) {
        if (!text.starts_with(word) || text.size() == word.size() || (text[word.size()] != ' ' && text[word.size()] != '\t'))
            continue;
        std::string_view type = trim(text.substr(word.size()));
        if (type.empty()) return false;  // the ordinary parser names the bad form
        list->push_back(std::string(type));
        return true;
    }
    return false;
}

}  // namespace

Result<TestDirectives> parseTestDirectives(std::string_view path, std::string_view source) {
    constexpr std::string_view kInput = "//TEST_INPUT";
    TestDirectives result;
    uint32_t lineNumber = 0;
    size_t lineStart = 0;
    while (lineStart <= source.size()) {
        size_t lineEnd = source.find('\n', lineStart);
        if (lineEnd == std::string_view::npos) lineEnd = source.size();
        std::string_view line = source.substr(lineStart, lineEnd - lineStart);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        ++lineNumber;
        size_t indent = line.find_first_not_of(" \t");
        if (indent != std::string_view::npos && line.substr(indent).starts_with(kInput)) {
            size_t after = indent + kInput.size();
            DirectiveLocation location{std::string(path), lineNumber, uint32_t(after + 1)};
            if (after >= line.size() || line[after] != ':')
                return makeError(location.text() + ": error: expected ':' after //TEST_INPUT");
            location.column += 1;
            if (parseSpecializationArg(line.substr(after + 1), result)) {
                lineStart = lineEnd + 1;
                continue;
            }
            Result<InputDirective> directive = parseInputDirective(line.substr(after + 1), location);
            if (!directive.ok()) return directive.error();
            result.inputs.push_back(std::move(directive.value()));
        }
        lineStart = lineEnd + 1;
    }
    return result;
}

}  // namespace facet::run
