#pragma once
// The one OpenGL loader: a table of GL 3.3 core entry points filled from a context's
// get-proc-address (glfwGetProcAddress or OSMesaGetProcAddress). No GL prototypes are declared
// (GL_GLEXT_PROTOTYPES stays undefined) and the members carry no gl prefix, so nothing here can
// bind to, or clash with, the libGL symbols that GLFW or OSMesa pull into the process.
//
// Each context owns its table: pointers from OSMesa dispatch into OSMesa's contexts, pointers
// from GLX into GLX's, and mixing them draws into the wrong place. make_current() on a context
// installs its table as this thread's current one; code that draws asks gl::current().

#include <GL/glcorearb.h>

namespace sks::gl {

// X(type, name): one entry point, loaded from "gl" #name.
#define SKS_GL_FUNCTIONS(X)                                       \
  X(PFNGLGETSTRINGPROC, GetString)                                \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                            \
  X(PFNGLGETERRORPROC, GetError)                                  \
  X(PFNGLENABLEPROC, Enable)                                      \
  X(PFNGLDISABLEPROC, Disable)                                    \
  X(PFNGLVIEWPORTPROC, Viewport)                                  \
  X(PFNGLSCISSORPROC, Scissor)                                    \
  X(PFNGLCLEARCOLORPROC, ClearColor)                              \
  X(PFNGLCLEARPROC, Clear)                                        \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation)                        \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                            \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                              \
  X(PFNGLREADPIXELSPROC, ReadPixels)                              \
  X(PFNGLFINISHPROC, Finish)                                      \
  X(PFNGLCREATESHADERPROC, CreateShader)                          \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                          \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                        \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                            \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                  \
  X(PFNGLDELETESHADERPROC, DeleteShader)                          \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                        \
  X(PFNGLATTACHSHADERPROC, AttachShader)                          \
  X(PFNGLDETACHSHADERPROC, DetachShader)                          \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                            \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                          \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                        \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                              \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)              \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                    \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                    \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)              \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                              \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                              \
  X(PFNGLBUFFERDATAPROC, BufferData)                              \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                        \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)    \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)            \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                              \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                          \
  X(PFNGLDRAWELEMENTSINSTANCEDPROC, DrawElementsInstanced)        \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)            \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                              \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                  \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                  \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                \
  X(PFNGLCOLORMASKPROC, ColorMask)                                \
  X(PFNGLCULLFACEPROC, CullFace)                                  \
  X(PFNGLFRONTFACEPROC, FrontFace)                                \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                        \
  X(PFNGLGENTEXTURESPROC, GenTextures)                            \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                      \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                            \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                        \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                              \
  X(PFNGLTEXIMAGE3DPROC, TexImage3D)                              \
  X(PFNGLFRAMEBUFFERTEXTURELAYERPROC, FramebufferTextureLayer)    \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                        \
  X(PFNGLTEXPARAMETERFVPROC, TexParameterfv)                      \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                    \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)              \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                    \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)          \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)      \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                  \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)            \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                  \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)    \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                    \
  X(PFNGLDRAWBUFFERPROC, DrawBuffer)                              \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)

struct Api {
#define SKS_GL_MEMBER(type, name) type name = nullptr;
  SKS_GL_FUNCTIONS(SKS_GL_MEMBER)
#undef SKS_GL_MEMBER
};

using GetProcAddress = void* (*)(const char* name);

// Throws std::runtime_error listing every entry point that `get_proc_address` cannot give.
Api load(GetProcAddress get_proc_address);

// The table of the context made current last on this thread.
void set_current(const Api* api);
// Throws std::logic_error when no context has been made current on this thread.
const Api& current();
// The same, or nullptr; for contexts that must forget their table when destroyed.
const Api* current_if_any();

// GL_NO_ERROR, or throws std::runtime_error naming `what` and the error code.
void check_error(const Api& api, const char* what);

}  // namespace sks::gl
