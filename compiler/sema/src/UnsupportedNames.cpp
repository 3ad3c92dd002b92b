// Names of Slang core-module features that Facet does not provide, each reported where it is used as a located
// E0002 naming the feature (rather than E0301, which would say the program is wrong).
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

struct UnsupportedName {
    std::string_view name;
    std::string_view why;
};

constexpr UnsupportedName kUnsupported[] = {
    {"Ptr", "pointer types ('Ptr<T>') are not supported: Slang generates pointers only for SPIR-V, C++ and "
            "CUDA, and Facet's targets are GLSL for Vulkan and for OpenGL"},
    {"DescriptorHandle", "bindless descriptor handles ('DescriptorHandle<T>') are not supported by Facet's "
                         "targets (GLSL for Vulkan and for OpenGL)"},
    {"Tuple", "tuple types ('Tuple<...>') are not supported yet"},
    {"makeTuple", "tuples ('makeTuple') are not supported yet"},
    {"Conditional", "'Conditional<T, condition>' fields are not supported yet"},
};

}  // namespace

bool Checker::reportUnsupportedName(const Node& at, std::string_view name) {
    for (const UnsupportedName& u : kUnsupported)
        if (u.name == name) {
            error(DiagCode::NotAvailableYet, at, std::string(u.why));
            return true;
        }
    return false;
}

}  // namespace facet::compiler::sema
