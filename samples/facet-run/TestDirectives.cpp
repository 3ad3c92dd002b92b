#include "TestDirectives.h"

#include "DirectiveReader.h"
#include "TestValues.h"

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
        if (text.back() == 'h' || text.back() == 'H')
            return makeError("'" + std::string(token) + "': half literals are not supported by facet-run (give the "
                             "bits as an integer: 1.0h is 0x3C00)");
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

Error errorAt(const DirectiveLocation& at, const std::string& message) {
    return makeError(at.text() + ": error: " + message);
}

/// `KIND(options):out,name=X` — the classic form: a value, then flags after a colon. Returns false in `keep`
/// for a line Slang's harness drops on GPU targets (`onlyCPULikeBinding`).
Result<InputDirective> parseClassicForm(DirectiveReader& in, InputDirective directive, bool& keep, bool nameRequired) {
    DirectiveLocation at = in.here();
    std::string_view kindName = in.word();
    if (kindName.empty())
        return errorAt(at, "unknown TEST_INPUT form " + in.found().substr(2) +
                               " (facet-run takes KIND(...):name=X, set NAME = VALUE, globalSpecializationArg, "
                               "entryPointSpecializationArg, type_conformance)");
    Result<InputValue> value = parseKindValue(in, kindName, at);
    if (!value.ok()) return value.error();
    directive.value = std::move(value.value());
    if (in.accept(':')) {
        while (!in.atEnd()) {
            DirectiveLocation flagAt = in.here();
            std::string_view flag = in.word();
            if (flag == "out") {
                if (directive.value.kind != InputValue::Kind::StorageBuffer)
                    return errorAt(flagAt, "only a ubuffer can be 'out' (facet-run reads back buffers only)");
                directive.value.output = true;
            } else if (flag == "name") {
                in.accept('=');  // older tests write `name outputBuffer`
                directive.name = std::string(in.path());
                if (directive.name.empty()) return in.errorHere("expected a parameter name after 'name'" + in.found());
            } else if (flag == "onlyCPULikeBinding") {
                keep = false;  // Slang's harness binds these only on CPU and CUDA targets
            } else {
                std::string shown = flag.empty() ? in.found().substr(2) : "'" + std::string(flag) + "'";
                return errorAt(flagAt, "unknown TEST_INPUT flag " + shown + " (supported: out, name)");
            }
            if (!in.atEnd()) FACET_TRY(in.expect(',', "between flags"));
        }
    } else if (!in.atEnd()) {
        return in.errorHere("expected ':' before the flags" + in.found());
    }
    if (directive.name.empty() && keep && nameRequired)
        return errorAt(directive.location, "the input has no name=: facet-run binds inputs by parameter name only");
    return directive;
}

/// `set NAME = value`, with an optional trailing ';' (Slang's harness ignores what follows the value).
Result<InputDirective> parseSetForm(DirectiveReader& in, InputDirective directive) {
    directive.name = std::string(in.path());
    if (directive.name.empty()) return in.errorHere("expected a parameter name after 'set'" + in.found());
    FACET_TRY(in.expect('=', ("after 'set " + directive.name + "'").c_str()));
    Result<InputValue> value = parseValue(in, 0);
    if (!value.ok()) return value.error();
    directive.value = std::move(value.value());
    in.accept(';');
    if (!in.atEnd()) return in.errorHere("unexpected text after the value" + in.found());
    return directive;
}

/// The type after a specialization-argument keyword: the rest of the line, its tokens joined as Slang's harness
/// joins them (spaces dropped: "Foo<int, 3>" is "Foo<int,3>").
Result<SpecializationDirective> parseSpecialization(DirectiveReader& in, const DirectiveLocation& at) {
    SpecializationDirective directive;
    directive.location = at;
    for (char c : in.rest())
        if (!std::isspace(static_cast<unsigned char>(c))) directive.typeExpression += c;
    if (directive.typeExpression.empty()) return errorAt(at, "expected a type after the specialization-argument keyword");
    return directive;
}

/// `type_conformance Derived : Base [= id]`.
Result<ConformanceDirective> parseConformance(DirectiveReader& in, const DirectiveLocation& at) {
    ConformanceDirective conformance;
    conformance.location = at;
    conformance.derivedType = in.typeName();
    if (conformance.derivedType.empty()) return in.errorHere("expected a type after 'type_conformance'" + in.found());
    FACET_TRY(in.expect(':', "between the type and its interface"));
    conformance.baseType = in.typeName();
    if (conformance.baseType.empty()) return in.errorHere("expected an interface after ':'" + in.found());
    if (in.accept('=')) {
        DirectiveLocation idAt = in.here();
        std::string_view token = in.token();
        int64_t id = 0;
        auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), id);
        if (token.empty() || error != std::errc() || end != token.data() + token.size() || id < 0)
            return errorAt(idAt, "expected a conformance id (a whole number), found '" + std::string(token) + "'");
        conformance.id = id;
    }
    if (!in.atEnd()) return in.errorHere("unexpected text after the conformance" + in.found());
    return conformance;
}

/// `//TEST(categories):COMMAND(arguments):options` or `//TEST:COMMAND:options`, the text after "//TEST".
Result<TestCommandLine> parseTestCommand(std::string_view text, const DirectiveLocation& location) {
    TestCommandLine command;
    command.location = location;
    size_t pos = 0;
    if (pos < text.size() && text[pos] == '(') {
        size_t close = text.find(')', pos);
        if (close == std::string_view::npos) return errorAt(location, "the //TEST( categories have no closing ')'");
        command.categories = std::string(text.substr(pos + 1, close - pos - 1));
        pos = close + 1;
    }
    if (pos >= text.size() || text[pos] != ':') return errorAt(location, "expected ':' after //TEST");
    ++pos;
    size_t nameEnd = pos;
    while (nameEnd < text.size() && (std::isalnum(static_cast<unsigned char>(text[nameEnd])) || text[nameEnd] == '_'))
        ++nameEnd;
    command.command = std::string(text.substr(pos, nameEnd - pos));
    pos = nameEnd;
    if (pos < text.size() && text[pos] == '(') {
        size_t close = text.find(')', pos);
        if (close == std::string_view::npos)
            return errorAt(location, "the arguments of //TEST:" + command.command + "( have no closing ')'");
        command.commandArguments = std::string(text.substr(pos + 1, close - pos - 1));
        pos = close + 1;
    }
    if (pos < text.size() && text[pos] == ':') ++pos;
    std::string_view options = text.substr(pos);
    size_t i = 0;
    while (i < options.size()) {
        while (i < options.size() && std::isspace(static_cast<unsigned char>(options[i]))) ++i;
        size_t begin = i;
        while (i < options.size() && !std::isspace(static_cast<unsigned char>(options[i]))) ++i;
        if (i > begin) command.options.emplace_back(options.substr(begin, i - begin));
    }
    return command;
}

}  // namespace

Result<InputDirective> parseInputDirective(std::string_view text, const DirectiveLocation& location) {
    TestDirectives parsed;
    FACET_TRY(parseInputLine(text, location, parsed));
    if (parsed.inputs.size() != 1) return errorAt(location, "the line gives no value");
    return parsed.inputs[0];
}

namespace {

/// A finished value: a child of the innermost open begin_object/begin_array, or a directive of its own.
void emitInput(TestDirectives& into, InputDirective directive) {
    if (into.openParents.empty()) {
        into.inputs.push_back(std::move(directive));
        return;
    }
    InputValue& parent = into.openParents.back().value;
    if (parent.kind == InputValue::Kind::Object) directive.value.fieldName = directive.name;
    parent.fields.push_back(std::move(directive.value));
}

/// `begin_object(type=T):name=PATH` or `begin_array:name=PATH` (Slang's hierarchical form).
Status parseBegin(DirectiveReader& in, InputDirective directive, bool object, TestDirectives& into) {
    directive.value.kind = object ? InputValue::Kind::Object : InputValue::Kind::Array;
    directive.value.location = directive.location;
    if (object && in.accept('(')) {
        while (!in.accept(')')) {
            DirectiveLocation at = in.here();
            if (in.atEnd()) return in.errorHere("'begin_object(' has no closing ')'");
            if (in.word() != "type") return errorAt(at, "unknown option of begin_object (supported: type)");
            FACET_TRY(in.expect('=', "after option 'type'"));
            directive.value.typeName = in.typeName();
            if (in.peek() != ')') FACET_TRY(in.expect(',', "between options"));
        }
    }
    if (in.accept(':')) {
        DirectiveLocation at = in.here();
        if (in.word() != "name") return errorAt(at, "expected name=PATH after ':'");
        in.accept('=');
        directive.name = std::string(in.path());
    }
    if (!in.atEnd()) return in.errorHere("unexpected text after the begin line" + in.found());
    if (directive.name.empty() && into.openParents.empty())
        return errorAt(directive.location, "the begin line has no name=: facet-run binds inputs by parameter name only");
    into.openParents.push_back(std::move(directive));
    return {};
}

}  // namespace

Status parseInputLine(std::string_view text, const DirectiveLocation& location, TestDirectives& into) {
    DirectiveReader in(text, location);
    in.skipSpace();
    InputDirective directive;
    directive.location = in.here();
    size_t saved = in.position();
    std::string_view keyword = in.word();
    if (keyword == "begin_object" || keyword == "begin_array")
        return parseBegin(in, std::move(directive), keyword == "begin_object", into);
    if (keyword == "end" && in.atEnd()) {
        if (into.openParents.empty()) return errorAt(directive.location, "'end' without a begin_object or begin_array");
        InputDirective closed = std::move(into.openParents.back());
        into.openParents.pop_back();
        emitInput(into, std::move(closed));
        return {};
    }
    if (keyword == "entryPointSpecializationArg" || keyword == "type" || keyword == "entryPointExistentialType" ||
        keyword == "globalSpecializationArg" || keyword == "global_type" || keyword == "globalExistentialType") {
        Result<SpecializationDirective> argument = parseSpecialization(in, directive.location);
        if (!argument.ok()) return argument.error();
        bool global = keyword.starts_with("global");
        (global ? into.globalSpecializationArgs : into.entryPointSpecializationArgs).push_back(argument.value());
        return {};
    }
    if (keyword == "type_conformance") {
        Result<ConformanceDirective> conformance = parseConformance(in, directive.location);
        if (!conformance.ok()) return conformance.error();
        into.conformances.push_back(conformance.value());
        return {};
    }
    if (keyword == "set") {
        Result<InputDirective> set = parseSetForm(in, std::move(directive));
        if (!set.ok()) return set.error();
        emitInput(into, std::move(set.value()));
        return {};
    }
    in.rewind(saved);
    bool keep = true;
    // Inside begin_array (or an object filled in order) a child needs no name.
    Result<InputDirective> classic = parseClassicForm(in, std::move(directive), keep, into.openParents.empty());
    if (!classic.ok()) return classic.error();
    if (keep) emitInput(into, std::move(classic.value()));
    return {};
}

Result<TestDirectives> parseTestDirectives(std::string_view path, std::string_view source) {
    constexpr std::string_view kInput = "//TEST_INPUT";
    constexpr std::string_view kTest = "//TEST";
    TestDirectives result;
    bool ignoreFile = false;
    uint32_t lineNumber = 0;
    size_t lineStart = 0;
    while (lineStart <= source.size()) {
        size_t lineEnd = source.find('\n', lineStart);
        if (lineEnd == std::string_view::npos) lineEnd = source.size();
        std::string_view line = source.substr(lineStart, lineEnd - lineStart);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        ++lineNumber;
        size_t indent = line.find_first_not_of(" \t");
        std::string_view text = indent == std::string_view::npos ? std::string_view() : line.substr(indent);
        if (text.starts_with(kInput)) {
            size_t after = indent + kInput.size();
            DirectiveLocation location{std::string(path), lineNumber, uint32_t(after + 1)};
            if (after >= line.size() || line[after] != ':')
                return errorAt(location, "expected ':' after //TEST_INPUT");
            location.column += 1;
            FACET_TRY(parseInputLine(line.substr(after + 1), location, result));
        } else if (text.starts_with("//TEST_IGNORE_FILE")) {
            ignoreFile = true;  // Slang's runner then runs none of the file's tests
        } else if (text.starts_with(kTest) && text.size() > kTest.size() &&
                   (text[kTest.size()] == '(' || text[kTest.size()] == ':')) {
            DirectiveLocation location{std::string(path), lineNumber, uint32_t(indent + 1)};
            Result<TestCommandLine> command = parseTestCommand(text.substr(kTest.size()), location);
            if (!command.ok()) return command.error();
            result.commands.push_back(std::move(command.value()));
        }
        lineStart = lineEnd + 1;
    }
    if (!result.openParents.empty())
        return errorAt(result.openParents.back().location, "this begin_object or begin_array has no 'end'");
    if (ignoreFile) result.commands.clear();
    return result;
}

}  // namespace facet::run
