#pragma once
// Writes a large, error-free Facet module for the front-end benchmark: units of interfaces with associated
// types and static requirements, conforming structs, a generic struct with a value parameter, a generic
// function over two bounds, a retroactive extension and a plain function with the usual statements. The text
// depends only on the requested size, so runs on different days compare.
#include <cstddef>
#include <string>

namespace facet::bench {

struct GeneratedModule {
    std::string text;
    size_t lines = 0;
    size_t functions = 0;  // function and method bodies, the unit "microseconds per function" divides by
};

/// At least `minLines` lines of source.
GeneratedModule generateModule(size_t minLines);

}  // namespace facet::bench
