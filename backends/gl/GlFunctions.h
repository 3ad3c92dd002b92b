#pragma once
// The table of every OpenGL entry point the backend uses, loaded through the context's getProcAddress.
// Why a table: linking gl* symbols directly binds them to whichever of glvnd and OSMesa comes first on the link
// line, and the wrong one fails silently (docs/architecture.md, "The RHI and its backends"). So the GL headers are included for enums and
// function-pointer types only (GL_GLEXT_PROTOTYPES stays undefined: a direct gl* call does not compile).
#include <GL/glcorearb.h>

#include "GlContext.h"
#include "facet/common/Result.h"

// GL 4.6 / ARB_texture_filter_anisotropic enums (same values as the EXT ones); glcorearb.h may predate them.
#ifndef GL_TEXTURE_MAX_ANISOTROPY
#define GL_TEXTURE_MAX_ANISOTROPY 0x84FE
#endif
#ifndef GL_MAX_TEXTURE_MAX_ANISOTROPY
#define GL_MAX_TEXTURE_MAX_ANISOTROPY 0x84FF
#endif

namespace facet::rhi::gl {

// X(function-pointer type, name without the "gl" prefix). Everything here is core in GL 4.5.
#define FACET_GL_FUNCTIONS(X)                                                                            \
    /* state and queries */                                                                              \
    X(PFNGLGETERRORPROC, GetError)                                                                       \
    X(PFNGLGETSTRINGPROC, GetString)                                                                     \
    X(PFNGLGETSTRINGIPROC, GetStringi)                                                                   \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                                                 \
    X(PFNGLGETINTEGER64VPROC, GetInteger64v)                                                             \
    X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)                                                             \
    X(PFNGLGETFLOATVPROC, GetFloatv)                                                                     \
    X(PFNGLENABLEPROC, Enable)                                                                           \
    X(PFNGLDISABLEPROC, Disable)                                                                         \
    X(PFNGLENABLEIPROC, Enablei)                                                                         \
    X(PFNGLDISABLEIPROC, Disablei)                                                                       \
    X(PFNGLDEBUGMESSAGECALLBACKPROC, DebugMessageCallback)                                               \
    X(PFNGLDEBUGMESSAGECONTROLPROC, DebugMessageControl)                                                 \
    X(PFNGLCLIPCONTROLPROC, ClipControl)                                                                 \
    X(PFNGLPROVOKINGVERTEXPROC, ProvokingVertex)                                                         \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                                 \
    X(PFNGLFLUSHPROC, Flush)                                                                             \
    X(PFNGLFINISHPROC, Finish)                                                                           \
    /* fixed-function state */                                                                           \
    X(PFNGLVIEWPORTINDEXEDFPROC, ViewportIndexedf)                                                       \
    X(PFNGLDEPTHRANGEINDEXEDPROC, DepthRangeIndexed)                                                     \
    X(PFNGLSCISSORPROC, Scissor)                                                                         \
    X(PFNGLCOLORMASKPROC, ColorMask)                                                                     \
    X(PFNGLDEPTHMASKPROC, DepthMask)                                                                     \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                                                     \
    X(PFNGLCULLFACEPROC, CullFace)                                                                       \
    X(PFNGLFRONTFACEPROC, FrontFace)                                                                     \
    X(PFNGLBLENDFUNCSEPARATEIPROC, BlendFuncSeparatei)                                                   \
    X(PFNGLBLENDEQUATIONSEPARATEIPROC, BlendEquationSeparatei)                                           \
    /* buffers */                                                                                        \
    X(PFNGLCREATEBUFFERSPROC, CreateBuffers)                                                             \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                                             \
    X(PFNGLNAMEDBUFFERSTORAGEPROC, NamedBufferStorage)                                                   \
    X(PFNGLNAMEDBUFFERSUBDATAPROC, NamedBufferSubData)                                                   \
    X(PFNGLGETNAMEDBUFFERSUBDATAPROC, GetNamedBufferSubData)                                             \
    X(PFNGLMAPNAMEDBUFFERRANGEPROC, MapNamedBufferRange)                                                 \
    X(PFNGLUNMAPNAMEDBUFFERPROC, UnmapNamedBuffer)                                                       \
    X(PFNGLCOPYNAMEDBUFFERSUBDATAPROC, CopyNamedBufferSubData)                                           \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                                                   \
    X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)                                                         \
    X(PFNGLBINDBUFFERSRANGEPROC, BindBuffersRange)                                                       \
    /* textures and samplers */                                                                          \
    X(PFNGLCREATETEXTURESPROC, CreateTextures)                                                           \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                                           \
    X(PFNGLTEXTURESTORAGE2DPROC, TextureStorage2D)                                                       \
    X(PFNGLTEXTUREBUFFERRANGEPROC, TextureBufferRange)                                                   \
    X(PFNGLTEXTURESUBIMAGE2DPROC, TextureSubImage2D)                                                     \
    X(PFNGLTEXTURESUBIMAGE3DPROC, TextureSubImage3D)                                                     \
    X(PFNGLGETTEXTURESUBIMAGEPROC, GetTextureSubImage)                                                   \
    X(PFNGLTEXTUREPARAMETERIPROC, TextureParameteri)                                                     \
    X(PFNGLBINDTEXTUREUNITPROC, BindTextureUnit)                                                         \
    X(PFNGLBINDTEXTURESPROC, BindTextures)                                                               \
    X(PFNGLBINDIMAGETEXTUREPROC, BindImageTexture)                                                       \
    X(PFNGLCREATESAMPLERSPROC, CreateSamplers)                                                           \
    X(PFNGLDELETESAMPLERSPROC, DeleteSamplers)                                                           \
    X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri)                                                     \
    X(PFNGLSAMPLERPARAMETERFPROC, SamplerParameterf)                                                     \
    X(PFNGLSAMPLERPARAMETERFVPROC, SamplerParameterfv)                                                   \
    X(PFNGLBINDSAMPLERPROC, BindSampler)                                                                 \
    X(PFNGLBINDSAMPLERSPROC, BindSamplers)                                                               \
    /* framebuffers */                                                                                   \
    X(PFNGLCREATEFRAMEBUFFERSPROC, CreateFramebuffers)                                                   \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                                   \
    X(PFNGLNAMEDFRAMEBUFFERTEXTUREPROC, NamedFramebufferTexture)                                         \
    X(PFNGLNAMEDFRAMEBUFFERTEXTURELAYERPROC, NamedFramebufferTextureLayer)                               \
    X(PFNGLNAMEDFRAMEBUFFERDRAWBUFFERSPROC, NamedFramebufferDrawBuffers)                                 \
    X(PFNGLNAMEDFRAMEBUFFERREADBUFFERPROC, NamedFramebufferReadBuffer)                                   \
    X(PFNGLCHECKNAMEDFRAMEBUFFERSTATUSPROC, CheckNamedFramebufferStatus)                                 \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                                         \
    X(PFNGLCLEARNAMEDFRAMEBUFFERFVPROC, ClearNamedFramebufferfv)                                         \
    X(PFNGLCLEARNAMEDFRAMEBUFFERUIVPROC, ClearNamedFramebufferuiv)                                       \
    X(PFNGLBLITNAMEDFRAMEBUFFERPROC, BlitNamedFramebuffer)                                               \
    /* programs */                                                                                       \
    X(PFNGLCREATESHADERPROC, CreateShader)                                                               \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                               \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                                             \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                                 \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                                       \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                                               \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                             \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                                               \
    X(PFNGLDETACHSHADERPROC, DetachShader)                                                               \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                                 \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                               \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                                     \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                             \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                                                   \
    /* program introspection (tests/layout-driver compares reflection with the driver's layouts) */      \
    X(PFNGLGETPROGRAMINTERFACEIVPROC, GetProgramInterfaceiv)                                             \
    X(PFNGLGETPROGRAMRESOURCEIVPROC, GetProgramResourceiv)                                               \
    X(PFNGLGETPROGRAMRESOURCENAMEPROC, GetProgramResourceName)                                           \
    X(PFNGLGETPROGRAMRESOURCEINDEXPROC, GetProgramResourceIndex)                                         \
    X(PFNGLGETUNIFORMINDICESPROC, GetUniformIndices)                                                     \
    X(PFNGLGETACTIVEUNIFORMSIVPROC, GetActiveUniformsiv)                                                 \
    /* vertex arrays */                                                                                  \
    X(PFNGLCREATEVERTEXARRAYSPROC, CreateVertexArrays)                                                   \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                                   \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                                         \
    X(PFNGLENABLEVERTEXARRAYATTRIBPROC, EnableVertexArrayAttrib)                                         \
    X(PFNGLVERTEXARRAYATTRIBFORMATPROC, VertexArrayAttribFormat)                                         \
    X(PFNGLVERTEXARRAYATTRIBIFORMATPROC, VertexArrayAttribIFormat)                                       \
    X(PFNGLVERTEXARRAYATTRIBBINDINGPROC, VertexArrayAttribBinding)                                       \
    X(PFNGLVERTEXARRAYBINDINGDIVISORPROC, VertexArrayBindingDivisor)                                     \
    X(PFNGLVERTEXARRAYVERTEXBUFFERPROC, VertexArrayVertexBuffer)                                         \
    X(PFNGLVERTEXARRAYELEMENTBUFFERPROC, VertexArrayElementBuffer)                                       \
    /* work */                                                                                           \
    X(PFNGLDRAWARRAYSINSTANCEDBASEINSTANCEPROC, DrawArraysInstancedBaseInstance)                         \
    X(PFNGLDRAWELEMENTSINSTANCEDBASEVERTEXBASEINSTANCEPROC, DrawElementsInstancedBaseVertexBaseInstance) \
    X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                                                         \
    X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)                                                             \
    /* synchronization and timestamps */                                                                 \
    X(PFNGLFENCESYNCPROC, FenceSync)                                                                     \
    X(PFNGLCLIENTWAITSYNCPROC, ClientWaitSync)                                                           \
    X(PFNGLGETSYNCIVPROC, GetSynciv)                                                                     \
    X(PFNGLDELETESYNCPROC, DeleteSync)                                                                   \
    X(PFNGLCREATEQUERIESPROC, CreateQueries)                                                             \
    X(PFNGLDELETEQUERIESPROC, DeleteQueries)                                                             \
    X(PFNGLQUERYCOUNTERPROC, QueryCounter)                                                               \
    X(PFNGLGETQUERYIVPROC, GetQueryiv)                                                                   \
    X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)

/// One device's GL entry points. Call as gl.CreateBuffers(...); valid while the device's context is current.
struct GlFunctions {
#define FACET_GL_DECLARE(type, name) type name = nullptr;
    FACET_GL_FUNCTIONS(FACET_GL_DECLARE)
#undef FACET_GL_DECLARE

    /// Fills the table; a missing entry point is an error naming it ("gl-egl: entry point glFoo missing").
    Status load(GlGetProcAddress getProcAddress, const char* platform);
};

}  // namespace facet::rhi::gl
