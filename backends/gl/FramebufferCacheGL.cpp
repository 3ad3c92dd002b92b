#include "FramebufferCacheGL.h"

#include <string>

namespace facet::rhi::gl {

bool FramebufferKey::operator==(const FramebufferKey& other) const {
    if (colorCount != other.colorCount || depth != other.depth) return false;
    for (uint32_t i = 0; i < colorCount; ++i)
        if (colors[i] != other.colors[i] || colorMips[i] != other.colorMips[i] ||
            colorLayers[i] != other.colorLayers[i])
            return false;
    return true;
}

size_t FramebufferCacheGL::KeyHash::operator()(const FramebufferKey& key) const {
    uint64_t h = key.depth * 0x9e3779b97f4a7c15ull + key.colorCount;
    for (uint32_t i = 0; i < key.colorCount; ++i)
        h = (h ^ (uint64_t(key.colors[i]) << 16 | uint64_t(key.colorMips[i]) << 8 | key.colorLayers[i])) *
            0x100000001b3ull;
    return size_t(h);
}

GLuint FramebufferCacheGL::get(const FramebufferKey& key, std::string& error) {
    auto it = m_framebuffers.find(key);
    if (it != m_framebuffers.end()) return it->second;
    GLuint fbo = 0;
    m_gl.CreateFramebuffers(1, &fbo);
    GLenum drawBuffers[kMaxColorAttachments];
    for (uint32_t i = 0; i < key.colorCount; ++i) {
        GLenum attachment = GL_COLOR_ATTACHMENT0 + i;
        // A cube face is a layer of the cube texture; 2D textures attach whole.
        if (key.colorIsCube[i])
            m_gl.NamedFramebufferTextureLayer(fbo, attachment, key.colors[i], key.colorMips[i], key.colorLayers[i]);
        else
            m_gl.NamedFramebufferTexture(fbo, attachment, key.colors[i], key.colorMips[i]);
        drawBuffers[i] = attachment;
    }
    if (key.depth) m_gl.NamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, key.depth, 0);
    if (key.colorCount) {
        m_gl.NamedFramebufferDrawBuffers(fbo, GLsizei(key.colorCount), drawBuffers);
        m_gl.NamedFramebufferReadBuffer(fbo, GL_COLOR_ATTACHMENT0);
    } else {
        GLenum none = GL_NONE;
        m_gl.NamedFramebufferDrawBuffers(fbo, 1, &none);
        m_gl.NamedFramebufferReadBuffer(fbo, GL_NONE);
    }
    GLenum status = m_gl.CheckNamedFramebufferStatus(fbo, GL_DRAW_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        m_gl.DeleteFramebuffers(1, &fbo);
        error = "framebuffer incomplete (status " + std::to_string(status) + ")";
        return 0;
    }
    m_framebuffers.emplace(key, fbo);
    return fbo;
}

void FramebufferCacheGL::forgetTexture(GLuint texture) {
    for (auto it = m_framebuffers.begin(); it != m_framebuffers.end();) {
        bool uses = it->first.depth == texture;
        for (uint32_t i = 0; i < it->first.colorCount; ++i) uses |= it->first.colors[i] == texture;
        if (uses) {
            m_gl.DeleteFramebuffers(1, &it->second);
            it = m_framebuffers.erase(it);
        } else {
            ++it;
        }
    }
}

void FramebufferCacheGL::clear() {
    for (auto& [key, fbo] : m_framebuffers) m_gl.DeleteFramebuffers(1, &fbo);
    m_framebuffers.clear();
}

}  // namespace facet::rhi::gl
