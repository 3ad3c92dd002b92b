#pragma once
// FBOs made on demand for render passes (and present), keyed by their attachments. A texture's destructor
// drops every FBO naming it, so a reused texture name never finds a stale FBO.
#include <cstdint>
#include <unordered_map>

#include "GlFunctions.h"
#include "facet/rhi/CommandEncoder.h"

namespace facet::rhi::gl {

/// The attachments of one FBO: texture names with mip and layer (cube face), plus the depth texture.
struct FramebufferKey {
    GLuint colors[kMaxColorAttachments] = {};
    uint8_t colorMips[kMaxColorAttachments] = {};
    uint8_t colorLayers[kMaxColorAttachments] = {};
    bool colorIsCube[kMaxColorAttachments] = {};
    uint32_t colorCount = 0;
    GLuint depth = 0;
    bool operator==(const FramebufferKey& other) const;
};

class FramebufferCacheGL {
public:
    explicit FramebufferCacheGL(const GlFunctions& gl) : m_gl(gl) {}
    ~FramebufferCacheGL() { clear(); }
    /// The FBO for the key, created and checked for completeness on first use; 0 with `error` set when the
    /// driver finds the combination incomplete.
    GLuint get(const FramebufferKey& key, std::string& error);
    void forgetTexture(GLuint texture);
    void clear();

private:
    struct KeyHash {
        size_t operator()(const FramebufferKey& key) const;
    };
    const GlFunctions& m_gl;
    std::unordered_map<FramebufferKey, GLuint, KeyHash> m_framebuffers;
};

}  // namespace facet::rhi::gl
