#include "Options.h"

#include <algorithm>
#include <functional>

#include "facet/common/ShaderStage.h"

namespace facet::compiler::driver {

namespace {

/// "--target=x" -> ("-target", "x"); "--emit=ast" -> ("-emit", "ast"); "-I" stays.
std::pair<std::string, std::optional<std::string>> splitOption(const std::string& argument) {
    std::string name = argument;
    std::optional<std::string> value;
    if (name.rfind("--", 0) == 0) name = name.substr(1);
    size_t equals = name.find('=');
    if (equals != std::string::npos && name.rfind("-D", 0) != 0) {
        value = name.substr(equals + 1);
        name = name.substr(0, equals);
    }
    return {name, value};
}

Result<Target> parseTarget(const std::string& text) {
    if (text == "spirv") return Target::Spirv;
    if (text == "spirv-asm" || text == "spirv-assembly") return Target::SpirvAsm;
    if (text == "glsl" || text == "glsl-vk") return Target::GlslVulkan;  // slangc's "glsl" is GLSL for Vulkan
    if (text == "glsl-gl") return Target::GlslGl;
    return makeError("unknown target '" + text + "' (expected spirv, spirv-asm, glsl, glsl-vk or glsl-gl)");
}

Result<std::string> parseStage(const std::string& text) {
    ShaderStage stage = ShaderStage::Compute;
    if (parseShaderStage(text, stage)) return std::string(shaderStageName(stage));  // "pixel" is "fragment"
    return makeError("unknown stage '" + text + "' (expected vertex, fragment, pixel or compute)");
}

Result<EmitKind> parseEmit(const std::string& text) {
    if (text == "tokens") return EmitKind::Tokens;
    if (text == "preprocessed") return EmitKind::Preprocessed;
    if (text == "ast") return EmitKind::Ast;
    if (text == "ir") return EmitKind::Ir;
    return makeError("unknown --emit kind '" + text + "' (expected tokens, preprocessed, ast or ir)");
}

/// A diagnostic id as slangc's warning options take it: "319", "0319" or "E0319".
Result<std::set<int>> parseCodes(const std::string& option, const std::string& text) {
    std::set<int> codes;
    size_t begin = 0;
    while (begin <= text.size()) {
        size_t end = text.find(',', begin);
        std::string id = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        std::string digits = (!id.empty() && (id[0] == 'E' || id[0] == 'e')) ? id.substr(1) : id;
        if (digits.empty() || digits.size() > 4 || digits.find_first_not_of("0123456789") != std::string::npos)
            return makeError(option + ": '" + id + "' is not a diagnostic id (write 319, 0319 or E0319)");
        codes.insert(std::stoi(digits));
        if (end == std::string::npos) break;
        begin = end + 1;
    }
    return codes;
}

/// -profile: GLSL 450 is what both targets emit; spirv_1_N picks the SPIR-V version; D3D shader models and
/// other GLSL versions are accepted with a warning that they do not apply. A stage profile (ps_5_0) names the
/// stage of the entry point as well.
Status applyProfile(Options& options, const std::string& text, std::string& stage) {
    std::string profile = text.substr(0, text.find('+'));  // "+capability" suffixes are not modelled
    if (profile != text)
        options.warnings.push_back("-profile " + text + ": capabilities after '+' are ignored (Facet targets "
                                   "Vulkan 1.3 and OpenGL 4.5 features as the device reports them)");
    if (profile.rfind("spirv_1_", 0) == 0 && profile.size() == 9 && profile[8] >= '0' && profile[8] <= '6') {
        options.spirvMinorVersion = profile[8] - '0';
        return Status::success();
    }
    if (profile == "glsl_450") return Status::success();
    if (profile.rfind("glsl_", 0) == 0) {
        options.warnings.push_back("-profile " + profile + ": Facet emits GLSL 450; the profile is ignored");
        return Status::success();
    }
    static const std::pair<const char*, const char*> kStagePrefixes[] = {
        {"vs_", "vertex"}, {"ps_", "fragment"}, {"cs_", "compute"}, {"sm_", ""}};
    for (const auto& [prefix, stageName] : kStagePrefixes) {
        if (profile.rfind(prefix, 0) != 0 || profile.size() < 6) continue;
        if (*stageName) stage = stageName;
        options.warnings.push_back("-profile " + profile +
                                   ": a Direct3D shader model does not apply to Facet's targets; it is ignored");
        return Status::success();
    }
    for (const char* unsupported : {"gs_", "hs_", "ds_"})
        if (profile.rfind(unsupported, 0) == 0)
            return makeError("-profile " + profile + ": geometry and tessellation stages are not supported "
                             "(Facet compiles vertex, fragment and compute entry points)");
    return makeError("unknown profile '" + profile + "' (expected glsl_450, spirv_1_0 ... spirv_1_6, sm_5_0 ... "
                     "sm_6_x, or vs_/ps_/cs_ with a shader model)");
}

struct Parser {
    Options options;
    std::string pendingStage;       // a -stage seen before any -entry
    bool sawRowMajor = false, sawColumnMajor = false;
    std::vector<std::string> unpairedOutputs;  // -o options with no -entry to their left
};

using Handler = std::function<Status(Parser&, const std::string& value)>;

struct OptionSpec {
    const char* name;
    const char* valueName;  // null: a flag
    const char* help;
    Handler handle;
};

Status addEntry(Parser& p, const std::string& name) {
    p.options.entryPoints.push_back({name, p.pendingStage, ""});
    p.pendingStage.clear();
    return Status::success();
}

Status setStage(Parser& p, const std::string& value) {
    auto stage = parseStage(value);
    if (!stage.ok()) return stage.error();
    // slangc's pairing: a stage belongs to the first -entry to its left; before any -entry it is the stage of
    // the one entry that follows.
    if (p.options.entryPoints.empty()) {
        if (!p.pendingStage.empty()) return makeError("-stage given twice before an -entry");
        p.pendingStage = stage.value();
        return Status::success();
    }
    EntryPointRequest& entry = p.options.entryPoints.back();
    if (!entry.stage.empty() && entry.stage != stage.value())
        return makeError("-entry " + entry.name + " has two stages (" + entry.stage + " and " + stage.value() + ")");
    entry.stage = stage.value();
    return Status::success();
}

const std::vector<OptionSpec>& optionTable() {
    static const std::vector<OptionSpec> table = {
        {"-I", "DIR", "add DIR to the #include and import search path (-IDIR works too)",
         [](Parser& p, const std::string& v) {
             p.options.includePaths.push_back(v);
             return Status::success();
         }},
        {"-D", "NAME[=VALUE]", "define a preprocessor macro (empty without VALUE; -DNAME works too)",
         [](Parser& p, const std::string& v) -> Status {
             size_t equals = v.find('=');
             std::string macro = v.substr(0, equals);
             if (macro.empty()) return makeError("-D needs a macro name");
             p.options.defines.emplace_back(macro, equals == std::string::npos ? "" : v.substr(equals + 1));
             return Status::success();
         }},
        {"-target", "T", "spirv, spirv-asm, glsl (= glsl-vk, GLSL for Vulkan) or glsl-gl (GLSL 450 for OpenGL)",
         [](Parser& p, const std::string& v) -> Status {
             auto target = parseTarget(v);
             if (!target.ok()) return target.error();
             if (p.options.target && *p.options.target != target.value())
                 return makeError("-target given twice (" + v + " after another target): facetc compiles for one "
                                  "target per run");
             p.options.target = target.value();
             return Status::success();
         }},
        {"-entry", "NAME", "an entry point (Type.name for a static method); may repeat", addEntry},
        {"-stage", "S", "vertex, fragment (or pixel) or compute: the stage of the -entry to its left", setStage},
        {"-o", "FILE", "output file of the -entry to its left (of the program when there is one entry)",
         [](Parser& p, const std::string& v) -> Status {
             if (p.options.entryPoints.empty()) {
                 p.unpairedOutputs.push_back(v);
                 return Status::success();
             }
             EntryPointRequest& entry = p.options.entryPoints.back();
             if (!entry.outputFile.empty())
                 return makeError("-entry " + entry.name + " has two -o files ('" + entry.outputFile + "' and '" +
                                  v + "')");
             entry.outputFile = v;
             return Status::success();
         }},
        {"-specialize", "ARGS", "generic arguments, comma-separated (global ones first, then each entry's); "
                                "repeated -specialize appends",
         [](Parser& p, const std::string& v) {
             for (std::string& arg : splitTopLevelCommas(v)) p.options.specializationArguments.push_back(std::move(arg));
             return Status::success();
         }},
        {"-profile", "P", "glsl_450, spirv_1_0 ... spirv_1_6 (SPIR-V version); sm_* are accepted and ignored",
         [](Parser& p, const std::string& v) { return applyProfile(p.options, v, p.pendingStage); }},
        {"-matrix-layout-row-major", nullptr, "matrices without a layout modifier store rows contiguously (Facet's default)",
         [](Parser& p, const std::string&) {
             p.sawRowMajor = true;
             p.options.matrixLayout = MatrixLayoutOption::RowMajor;
             return Status::success();
         }},
        {"-matrix-layout-column-major", nullptr, "matrices without a layout modifier store columns (slangc's default)",
         [](Parser& p, const std::string&) {
             p.sawColumnMajor = true;
             p.options.matrixLayout = MatrixLayoutOption::ColumnMajor;
             return Status::success();
         }},
        {"-warnings-as-errors", "all|IDS", "treat all warnings, or the listed ids (319,E0114), as errors",
         [](Parser& p, const std::string& v) -> Status {
             if (v == "all") {
                 p.options.warningsAsErrors = true;
                 return Status::success();
             }
             auto codes = parseCodes("-warnings-as-errors", v);
             if (!codes.ok()) return codes.error();
             p.options.warningsAsErrorsCodes.insert(codes.value().begin(), codes.value().end());
             return Status::success();
         }},
        {"-warnings-disable", "IDS", "do not report the listed warning ids (-Wno-ID works too)",
         [](Parser& p, const std::string& v) -> Status {
             auto codes = parseCodes("-warnings-disable", v);
             if (!codes.ok()) return codes.error();
             p.options.disabledWarnings.insert(codes.value().begin(), codes.value().end());
             return Status::success();
         }},
        {"-O", "LEVEL", "-O0 (default) ... -O3: run the SPIRV-Tools optimizer on SPIR-V (-O is -O1)",
         [](Parser& p, const std::string& v) -> Status {
             static const std::pair<const char*, int> kLevels[] = {
                 {"0", 0}, {"none", 0}, {"1", 1}, {"default", 1}, {"", 1}, {"2", 2}, {"high", 2}, {"3", 3}, {"maximal", 3}};
             for (const auto& [name, level] : kLevels)
                 if (v == name) {
                     p.options.optimizationLevel = level;
                     return Status::success();
                 }
             return makeError("unknown optimization level '-O" + v + "' (expected -O0, -O1, -O2 or -O3)");
         }},
        {"-g", "[LEVEL]", "debug information: OpLine/OpSource in SPIR-V, #line in GLSL (-g0 turns it off)",
         [](Parser& p, const std::string& v) -> Status {
             if (v == "0" || v == "none") {
                 p.options.debugInfo = false;
                 return Status::success();
             }
             static const char* kAccepted[] = {"", "1", "2", "3", "minimal", "standard", "maximal", "default-format", "dwarf"};
             if (std::find(std::begin(kAccepted), std::end(kAccepted), v) == std::end(kAccepted))
                 return makeError("unknown debug level '-g" + v + "' (expected -g, -g0 ... -g3)");
             p.options.debugInfo = true;
             return Status::success();
         }},
        {"-line-directive-mode", "MODE", "none: no #line in GLSL; default, standard, glsl: #line with -g",
         [](Parser& p, const std::string& v) -> Status {
             if (v == "none") p.options.lineDirectives = false;
             else if (v == "default" || v == "standard" || v == "glsl") p.options.lineDirectives = true;
             else if (v == "source-map")
                 return makeError("-line-directive-mode source-map: Facet writes no source maps (use none, "
                                  "default, standard or glsl)");
             else
                 return makeError("unknown -line-directive-mode '" + v + "' (expected none, default, standard or glsl)");
             return Status::success();
         }},
        {"-depfile", "FILE", "write the inputs the compile read as a make rule for the outputs",
         [](Parser& p, const std::string& v) {
             p.options.depfile = v;
             return Status::success();
         }},
        {"-reflection-json", "FILE", "write the program's reflection as JSON (docs/reflection-json.md)",
         [](Parser& p, const std::string& v) {
             p.options.reflectionJsonFile = v;
             return Status::success();
         }},
        {"-no-codegen", nullptr, "check and lay out the program (reflection, depfile) without writing code",
         [](Parser& p, const std::string&) {
             p.options.noCodegen = true;
             return Status::success();
         }},
        {"-skip-spirv-validation", nullptr, "do not run spirv-val on the SPIR-V facetc writes",
         [](Parser& p, const std::string&) {
             p.options.validateSpirv = false;
             return Status::success();
         }},
        {"-emit", "KIND", "print tokens, preprocessed source, the checked ast or the ir (--emit=ast)",
         [](Parser& p, const std::string& v) -> Status {
             auto emit = parseEmit(v);
             if (!emit.ok()) return emit.error();
             if (p.options.emit != EmitKind::None && p.options.emit != emit.value())
                 return makeError("two different --emit kinds (-E and -dump-ir are --emit kinds too)");
             p.options.emit = emit.value();
             return Status::success();
         }},
        {"-E", nullptr, "print the preprocessed source (--emit=preprocessed)",
         [](Parser& p, const std::string&) -> Status {
             if (p.options.emit != EmitKind::None && p.options.emit != EmitKind::Preprocessed)
                 return makeError("two different --emit kinds (-E and -dump-ir are --emit kinds too)");
             p.options.emit = EmitKind::Preprocessed;
             return Status::success();
         }},
        {"-dump-ir", nullptr, "print the IR (--emit=ir): the lowered module, or each -entry's specialized kernel",
         [](Parser& p, const std::string&) -> Status {
             if (p.options.emit != EmitKind::None && p.options.emit != EmitKind::Ir)
                 return makeError("two different --emit kinds (-E and -dump-ir are --emit kinds too)");
             p.options.emit = EmitKind::Ir;
             return Status::success();
         }},
        {"-lang", "LANG", "slang or hlsl (both are read as Slang)",
         [](Parser& p, const std::string& v) -> Status {
             if (v == "slang" || v == "hlsl") return Status::success();
             return makeError("-lang " + v + ": facetc reads Slang and HLSL only");
         }},
        {"-emit-spirv-via-glsl", nullptr, "accepted: facetc always makes SPIR-V from its GLSL through glslang",
         [](Parser&, const std::string&) { return Status::success(); }},
        {"-h", nullptr, "this text (also -help, --help)",
         [](Parser& p, const std::string&) {
             p.options.help = true;
             return Status::success();
         }},
        {"-version", nullptr, "the compiler's version (also -v)",
         [](Parser& p, const std::string&) {
             p.options.version = true;
             return Status::success();
         }},
    };
    return table;
}

const OptionSpec* findOption(const std::string& name) {
    std::string canonical = name;
    if (name == "-help") canonical = "-h";
    if (name == "-v") canonical = "-version";
    if (name == "-output-preprocessor") canonical = "-E";
    if (name == "-skip-codegen") canonical = "-no-codegen";
    for (const OptionSpec& spec : optionTable())
        if (canonical == spec.name) return &spec;
    return nullptr;
}

std::string optionNames() {
    std::string names;
    for (const OptionSpec& spec : optionTable()) names += (names.empty() ? "" : ", ") + std::string(spec.name);
    return names;
}

/// Options whose value may be glued to the name: -Ishaders, -DNAME=1, -O2, -g2, -Wno-319.
bool splitGlued(std::string& name, std::optional<std::string>& value) {
    for (const char* prefix : {"-I", "-D", "-O", "-g"})
        if (name.rfind(prefix, 0) == 0 && name.size() > 2 && !findOption(name)) {
            value = name.substr(2);
            name = prefix;
            return true;
        }
    return false;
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
    Parser p;
    bool onlyInputs = false;
    for (size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (onlyInputs || argument.empty() || argument[0] != '-' || argument == "-") {
            p.options.inputFiles.push_back(argument);
            continue;
        }
        if (argument == "--") {
            onlyInputs = true;
            continue;
        }
        auto [name, inlineValue] = splitOption(argument);
        if (name.rfind("-Wno-", 0) == 0) {
            auto codes = parseCodes("-Wno-", name.substr(5));
            if (!codes.ok()) return codes.error();
            p.options.disabledWarnings.insert(codes.value().begin(), codes.value().end());
            continue;
        }
        if (!inlineValue) splitGlued(name, inlineValue);
        const OptionSpec* spec = findOption(name);
        if (!spec) return makeError("unknown option '" + argument + "'; the options are: " + optionNames());
        std::string value;
        // -O and -g take their value glued only: a bare -O or -g is a flag.
        const bool gluedOnly = name == "-O" || name == "-g";
        if (inlineValue) {
            if (!spec->valueName) return makeError("option " + name + " takes no value");
            value = *inlineValue;
        } else if (spec->valueName && !gluedOnly) {
            if (i + 1 >= arguments.size()) return makeError("option " + name + " needs a value (" + spec->valueName + ")");
            value = arguments[++i];
        }
        Status handled = spec->handle(p, value);
        if (!handled.ok()) return handled.error();
    }
    Options& options = p.options;
    if (options.help || options.version) return options;
    if (options.inputFiles.empty()) return makeError("no input file");
    if (p.sawRowMajor && p.sawColumnMajor)
        return makeError("-matrix-layout-row-major and -matrix-layout-column-major conflict: give one");
    if (!p.pendingStage.empty()) {
        // slangc: a -stage with no -entry names the entry point `main`.
        if (options.entryPoints.empty()) options.entryPoints.push_back({"main", p.pendingStage, ""});
        else return makeError("-stage " + p.pendingStage + " has no -entry to its left");
    }
    if (p.unpairedOutputs.size() > 1)
        return makeError("several -o before the first -entry ('" + p.unpairedOutputs[0] + "', '" +
                         p.unpairedOutputs[1] + "'): each -o pairs with the -entry to its left");
    if (!p.unpairedOutputs.empty()) {
        // With one entry point, an -o anywhere is its output; with several it must follow its entry.
        if (options.entryPoints.size() == 1 && options.entryPoints[0].outputFile.empty())
            options.entryPoints[0].outputFile = p.unpairedOutputs[0];
        else if (options.entryPoints.size() > 1)
            return makeError("-o " + p.unpairedOutputs[0] + " comes before any -entry of several: each -o pairs "
                             "with the -entry to its left");
        else
            options.outputFile = p.unpairedOutputs[0];
    }
    const bool frontEndOnly = options.emit == EmitKind::Tokens || options.emit == EmitKind::Preprocessed ||
                              options.emit == EmitKind::Ast;
    if (frontEndOnly && options.inputFiles.size() > 1)
        return makeError("--emit=tokens, preprocessed and ast print one file: give one input");
    if (frontEndOnly && options.target)
        return makeError("-target and --emit=" + std::string(options.emit == EmitKind::Ast ? "ast" : "tokens/preprocessed") +
                         " conflict: the front-end emit kinds stop before code generation");
    if (options.noCodegen && options.emit == EmitKind::Ir)
        return makeError("-no-codegen and -dump-ir conflict: -no-codegen stops before the IR is printed");
    return options;
}

std::string usageText() {
    std::string text = "usage: facetc [options] [--] FILE.slang...\n";
    for (const OptionSpec& spec : optionTable()) {
        std::string left = std::string("  ") + spec.name + (spec.valueName ? std::string(" ") + spec.valueName : "");
        if (left.size() < 28) left.resize(28, ' ');
        else left += " ";
        text += left + spec.help + "\n";
    }
    text += "Without -entry, every function with a [shader(\"...\")] attribute is compiled. Diagnostics go to\n"
            "stderr as file:line:col: error ECODE: message; the exit code is 0 only when there is no error.\n";
    return text;
}

}  // namespace facet::compiler::driver
