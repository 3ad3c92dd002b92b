#include "Options.h"

namespace facet::compiler::driver {

namespace {

/// "--target=x" -> ("-target", "x"); "--emit=ast" -> ("-emit", "ast"); "-I" stays.
std::pair<std::string, std::optional<std::string>> splitOption(const std::string& argument) {
    std::string name = argument;
    std::optional<std::string> value;
    if (name.rfind("--", 0) == 0) name = name.substr(1);
    size_t equals = name.find('=');
    if (equals != std::string::npos && name[0] == '-') {
        value = name.substr(equals + 1);
        name = name.substr(0, equals);
    }
    return {name, value};
}

Result<Target> parseTarget(const std::string& text) {
    if (text == "spirv") return Target::Spirv;
    if (text == "spirv-asm") return Target::SpirvAsm;
    if (text == "glsl-vk") return Target::GlslVulkan;
    if (text == "glsl-gl") return Target::GlslGl;
    return makeError("unknown target '" + text + "' (expected spirv, spirv-asm, glsl-vk or glsl-gl)");
}

Result<EmitKind> parseEmit(const std::string& text) {
    if (text == "tokens") return EmitKind::Tokens;
    if (text == "preprocessed") return EmitKind::Preprocessed;
    if (text == "ast") return EmitKind::Ast;
    if (text == "ir") return EmitKind::Ir;
    return makeError("unknown --emit kind '" + text + "' (expected tokens, preprocessed, ast or ir)");
}

}  // namespace

std::vector<std::string> splitTopLevelCommas(const std::string& text) {
    std::vector<std::string> parts;
    std::string current;
    int depth = 0;
    for (char c : text) {
        if (c == '<' || c == '(') ++depth;
        if (c == '>' || c == ')') --depth;
        if (c == ',' && depth == 0) {
            parts.push_back(current);
            current.clear();
        } else if (c != ' ' || depth > 0) {
            current += c;
        }
    }
    if (!current.empty() || !parts.empty()) parts.push_back(current);
    return parts;
}

Result<Options> parseOptions(const std::vector<std::string>& arguments) {
    Options options;
    for (size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (argument.empty() || argument[0] != '-' || argument == "-") {
            if (!options.inputFile.empty())
                return makeError("more than one input file: '" + options.inputFile + "' and '" + argument + "'");
            options.inputFile = argument;
            continue;
        }
        auto [name, inlineValue] = splitOption(argument);
        // -I and -D also take their value glued on: -Ishaders, -DNAME=1.
        if (!inlineValue && (name.rfind("-I", 0) == 0 || name.rfind("-D", 0) == 0) && name.size() > 2) {
            inlineValue = name.substr(2);
            name = name.substr(0, 2);
        }
        auto value = [&]() -> Result<std::string> {
            if (inlineValue) return *inlineValue;
            if (i + 1 >= arguments.size()) return makeError("option " + name + " needs a value");
            return arguments[++i];
        };
        if (name == "-h" || name == "-help") {
            options.help = true;
        } else if (name == "-version") {
            options.version = true;
        } else if (name == "-I") {
            auto v = value();
            if (!v.ok()) return v.error();
            options.includePaths.push_back(v.value());
        } else if (name == "-D") {
            auto v = value();
            if (!v.ok()) return v.error();
            size_t equals = v.value().find('=');
            std::string macro = v.value().substr(0, equals);
            if (macro.empty()) return makeError("-D needs a macro name");
            options.defines.emplace_back(macro, equals == std::string::npos ? "1" : v.value().substr(equals + 1));
        } else if (name == "-target") {
            auto v = value();
            if (!v.ok()) return v.error();
            auto target = parseTarget(v.value());
            if (!target.ok()) return target.error();
            options.target = target.value();
        } else if (name == "-entry") {
            auto v = value();
            if (!v.ok()) return v.error();
            options.entryPoints.push_back({v.value(), ""});
        } else if (name == "-stage") {
            auto v = value();
            if (!v.ok()) return v.error();
            if (v.value() != "vertex" && v.value() != "fragment" && v.value() != "compute")
                return makeError("unknown stage '" + v.value() + "' (expected vertex, fragment or compute)");
            // A stage belongs to the -entry before it (slangc's pairing); a stage first opens an entry.
            if (options.entryPoints.empty() || !options.entryPoints.back().stage.empty())
                options.entryPoints.push_back({"", v.value()});
            else
                options.entryPoints.back().stage = v.value();
        } else if (name == "-o") {
            auto v = value();
            if (!v.ok()) return v.error();
            options.outputFile = v.value();
        } else if (name == "-specialize") {
            auto v = value();
            if (!v.ok()) return v.error();
            options.specializationArguments = splitTopLevelCommas(v.value());
        } else if (name == "-reflection-json") {
            auto v = value();
            if (!v.ok()) return v.error();
            options.reflectionJsonFile = v.value();
        } else if (name == "-emit") {
            auto v = value();
            if (!v.ok()) return v.error();
            auto emit = parseEmit(v.value());
            if (!emit.ok()) return emit.error();
            options.emit = emit.value();
        } else {
            return makeError("unknown option '" + argument + "' (facetc --help lists them)");
        }
    }
    if (options.inputFile.empty() && !options.help && !options.version) return makeError("no input file");
    for (const EntryPointRequest& entry : options.entryPoints)
        if (entry.name.empty()) return makeError("-stage " + entry.stage + " has no -entry before it");
    return options;
}

std::string usageText() {
    return "usage: facetc FILE.slang [options]\n"
           "  -I DIR                  add DIR to the #include and import search path\n"
           "  -D NAME[=VALUE]         define a preprocessor macro (VALUE defaults to 1)\n"
           "  -target T               spirv, spirv-asm, glsl-vk or glsl-gl\n"
           "  -entry NAME             entry point; may repeat, each followed by its -stage\n"
           "  -stage S                vertex, fragment or compute\n"
           "  -o FILE                 output file\n"
           "  -specialize ARGS        the entry point's generic arguments, comma-separated\n"
           "  -reflection-json FILE   write reflection as JSON\n"
           "  --emit=KIND             print tokens, preprocessed source, the checked ast or the ir\n"
           "  --help, --version\n"
           "Diagnostics go to stderr as file:line:col: error ECODE: message; the exit code is 0 only\n"
           "when there is no error.\n";
}

}  // namespace facet::compiler::driver
