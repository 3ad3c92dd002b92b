#pragma once
// The corpus of struct shapes under tests/layout-driver/shapes/: one .slang file per shape, each a compute
// kernel `computeMain` that reads every field of its block into `gOut` (a driver drops members nothing reads).
// Two optional directive lines steer the test:
//   //LAYOUT-DRIVER-ARGS: T1; T2       type arguments for the entry point's generic parameters, in order
//   //LAYOUT-DRIVER-UNSUPPORTED: text  the compiler refuses the shape today with a message containing `text`
//   //LAYOUT-DRIVER-UNSUPPORTED-GL: text  the same for the GL target only (Vulkan compiles and is compared)
#include <string>
#include <vector>

namespace facet::layoutdriver {

struct Shape {
    std::string name;  // the file's stem ("vec3-then-scalar")
    std::string path;  // absolute path of the .slang file
    std::string source;
    std::vector<std::string> typeArgs;
    std::string unsupported;    // empty: the shape must compile and agree
    std::string unsupportedGl;  // the GL target alone refuses it (empty: as `unsupported` says)
};

/// Every shape in the corpus folder, sorted by name. Aborts the run when the folder is missing or empty, so a
/// wrong path cannot pass as "no shapes".
const std::vector<Shape>& shapeCorpus();
/// A shape by name; aborts when it does not exist (the C++ mirror tests name shapes explicitly).
const Shape& shapeNamed(const std::string& name);

}  // namespace facet::layoutdriver
