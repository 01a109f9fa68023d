// The host's view of its GL state. The test sets an odd value on every piece
// of GLES 3.0 state a module call could change (not only the header's list),
// calls every GL-touching public entry point one at a time, and after each
// call compares every value with what the host set: a change names the call
// and the state. The test reaches GL through its own table, loaded by name,
// so it shares nothing with the module's.
#include <GLES3/gl3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "core/context.h"
#include "render/gpu_mips.h"
#include "support/gl_fixture.h"
#include "support/images.h"
#include "support/mirror_sphere.h"

namespace lc_test {
namespace {

constexpr GLenum kTextureCubeMapSeamless = 0x884F;  // desktop GL only; always on in ES

// Every GL entry point the test calls itself.
// A table aligned by hand, so clang-format leaves it alone.
// clang-format off
#define LC_HOST_GL_FUNCTIONS(X)                                                                                     \
    X(ACTIVETEXTURE, ActiveTexture) X(ATTACHSHADER, AttachShader) X(BINDBUFFER, BindBuffer)                         \
    X(BINDBUFFERRANGE, BindBufferRange) X(BINDFRAMEBUFFER, BindFramebuffer) X(BINDRENDERBUFFER, BindRenderbuffer)   \
    X(BINDSAMPLER, BindSampler) X(BINDTEXTURE, BindTexture) X(BINDTRANSFORMFEEDBACK, BindTransformFeedback)         \
    X(BINDVERTEXARRAY, BindVertexArray) X(BLENDCOLOR, BlendColor) X(BLENDEQUATIONSEPARATE, BlendEquationSeparate)   \
    X(BLENDFUNCSEPARATE, BlendFuncSeparate) X(BUFFERDATA, BufferData)                                               \
    X(CHECKFRAMEBUFFERSTATUS, CheckFramebufferStatus) X(CLEARCOLOR, ClearColor) X(CLEARDEPTHF, ClearDepthf)         \
    X(CLEARSTENCIL, ClearStencil) X(COLORMASK, ColorMask) X(COMPILESHADER, CompileShader)                           \
    X(CREATEPROGRAM, CreateProgram) X(CREATESHADER, CreateShader) X(CULLFACE, CullFace)                             \
    X(DELETEBUFFERS, DeleteBuffers) X(DELETEFRAMEBUFFERS, DeleteFramebuffers) X(DELETEPROGRAM, DeleteProgram)       \
    X(DELETERENDERBUFFERS, DeleteRenderbuffers) X(DELETESAMPLERS, DeleteSamplers) X(DELETESHADER, DeleteShader)     \
    X(DELETETEXTURES, DeleteTextures) X(DELETETRANSFORMFEEDBACKS, DeleteTransformFeedbacks)                         \
    X(DELETEVERTEXARRAYS, DeleteVertexArrays) X(DEPTHFUNC, DepthFunc) X(DEPTHMASK, DepthMask)                       \
    X(DEPTHRANGEF, DepthRangef) X(DISABLE, Disable) X(DRAWBUFFERS, DrawBuffers) X(ENABLE, Enable)                   \
    X(ENABLEVERTEXATTRIBARRAY, EnableVertexAttribArray) X(FRAMEBUFFERRENDERBUFFER, FramebufferRenderbuffer)         \
    X(FRONTFACE, FrontFace) X(GENBUFFERS, GenBuffers) X(GENFRAMEBUFFERS, GenFramebuffers)                           \
    X(GENRENDERBUFFERS, GenRenderbuffers) X(GENSAMPLERS, GenSamplers) X(GENTEXTURES, GenTextures)                   \
    X(GENTRANSFORMFEEDBACKS, GenTransformFeedbacks) X(GENVERTEXARRAYS, GenVertexArrays)                             \
    X(GETBOOLEANV, GetBooleanv) X(GETERROR, GetError) X(GETFLOATV, GetFloatv) X(GETINTEGER64I_V, GetInteger64i_v)  \
    X(GETINTEGERI_V, GetIntegeri_v) X(GETINTEGERV, GetIntegerv) X(GETPROGRAMIV, GetProgramiv)                       \
    X(GETSTRING, GetString) X(GETVERTEXATTRIBFV, GetVertexAttribfv) X(GETVERTEXATTRIBIV, GetVertexAttribiv)         \
    X(HINT, Hint) X(ISENABLED, IsEnabled) X(ISPROGRAM, IsProgram) X(LINEWIDTH, LineWidth)                           \
    X(LINKPROGRAM, LinkProgram) X(PIXELSTOREI, PixelStorei) X(POLYGONOFFSET, PolygonOffset)                         \
    X(READBUFFER, ReadBuffer) X(RENDERBUFFERSTORAGE, RenderbufferStorage) X(SAMPLECOVERAGE, SampleCoverage)         \
    X(SCISSOR, Scissor) X(SHADERSOURCE, ShaderSource) X(STENCILFUNCSEPARATE, StencilFuncSeparate)                   \
    X(STENCILMASKSEPARATE, StencilMaskSeparate) X(STENCILOPSEPARATE, StencilOpSeparate) X(TEXSTORAGE2D, TexStorage2D) \
    X(USEPROGRAM, UseProgram)                                                                                       \
    X(VERTEXATTRIB4F, VertexAttrib4f) X(VERTEXATTRIBPOINTER, VertexAttribPointer) X(VIEWPORT, Viewport)
// clang-format on

struct HostGl {
#define LC_HOST_GL_MEMBER(upper, name) PFNGL##upper##PROC name = nullptr;
    LC_HOST_GL_FUNCTIONS(LC_HOST_GL_MEMBER)
#undef LC_HOST_GL_MEMBER
    bool is_gles = true;

    // Loads every function through the platform; false names the first missing one.
    bool load(lc_platform* platform, std::string* missing) {
#define LC_HOST_GL_LOAD(upper, name)                                                                 \
    name = reinterpret_cast<PFNGL##upper##PROC>(lc_platform_get_proc_address(platform, "gl" #name)); \
    if (!name) {                                                                                     \
        *missing = "gl" #name;                                                                       \
        return false;                                                                                \
    }
        LC_HOST_GL_FUNCTIONS(LC_HOST_GL_LOAD)
#undef LC_HOST_GL_LOAD
        const char* version = reinterpret_cast<const char*>(GetString(GL_VERSION));
        is_gles = version && std::string(version).find("OpenGL ES") != std::string::npos;
        return true;
    }

    GLint integer(GLenum name) const {
        GLint value = 0;
        GetIntegerv(name, &value);
        return value;
    }
};

// ---------------------------------------------------------------------------
// The snapshot: a table of named rows, each read by one getter. Adding a
// value is one row.
// ---------------------------------------------------------------------------

using Values = std::vector<double>;  // every GL value fits a double exactly (ints, GLint64 offsets, floats)

struct StateRow {
    std::string name;
    std::function<Values(const HostGl&)> get;
    // The host's value is the default on purpose (the module sets the other
    // value, e.g. depth test on), so the sentinel check below skips it.
    bool sentinel_is_default = false;
};

// How far up the test goes. The module binds units 0..LC_MAX_TEXTURE_UNITS-1
// and uniform-buffer points 0..7; the test watches well beyond both.
constexpr int kMaxWatchedUnits = 32;
constexpr int kMaxWatchedUniformBuffers = 36;
constexpr int kMaxWatchedDrawBuffers = 8;
constexpr int kMaxWatchedAttributes = 16;
constexpr int kHostVaoAttributes = 4;  // the host's own VAO enables and points these

struct Limits {
    int units = 0, uniform_buffers = 0, draw_buffers = 0, attributes = 0, uniform_alignment = 0;
    float line_width_max = 1.0f;

    static Limits of(const HostGl& gl) {
        Limits l;
        l.units = std::min(gl.integer(GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS), kMaxWatchedUnits);
        l.uniform_buffers = std::min(gl.integer(GL_MAX_UNIFORM_BUFFER_BINDINGS), kMaxWatchedUniformBuffers);
        l.draw_buffers =
            std::min({gl.integer(GL_MAX_DRAW_BUFFERS), gl.integer(GL_MAX_COLOR_ATTACHMENTS), kMaxWatchedDrawBuffers});
        l.attributes = std::min(gl.integer(GL_MAX_VERTEX_ATTRIBS), kMaxWatchedAttributes);
        l.uniform_alignment = std::max(gl.integer(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT), 1);
        GLfloat range[2] = {1.0f, 1.0f};
        gl.GetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
        l.line_width_max = range[1];
        return l;
    }
};

std::string hex(GLenum value) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%04X", unsigned(value));
    return text;
}

std::vector<StateRow> state_table(const HostGl& host, const Limits& limits) {
    std::vector<StateRow> rows;
    auto ints = [&](std::string name, GLenum pname, int count = 1) {
        rows.push_back({std::move(name), [pname, count](const HostGl& gl) {
                            GLint v[4] = {};
                            gl.GetIntegerv(pname, v);
                            return Values(v, v + count);
                        }});
    };
    auto floats = [&](std::string name, GLenum pname, int count = 1) {
        rows.push_back({std::move(name), [pname, count](const HostGl& gl) {
                            GLfloat v[4] = {};
                            gl.GetFloatv(pname, v);
                            return Values(v, v + count);
                        }});
    };
    auto bools = [&](std::string name, GLenum pname, int count = 1) {
        rows.push_back({std::move(name), [pname, count](const HostGl& gl) {
                            GLboolean v[4] = {};
                            gl.GetBooleanv(pname, v);
                            return Values(v, v + count);
                        }});
    };
    auto enabled = [&](std::string name, GLenum cap, bool sentinel_is_default = false) {
        rows.push_back({std::move(name), [cap](const HostGl& gl) { return Values{double(gl.IsEnabled(cap))}; },
                        sentinel_is_default});
    };
#define LC_INTS(pname, ...) ints(#pname, pname, ##__VA_ARGS__)
#define LC_FLOATS(pname, ...) floats(#pname, pname, ##__VA_ARGS__)
#define LC_BOOLS(pname, ...) bools(#pname, pname, ##__VA_ARGS__)
#define LC_ENABLED(cap, ...) enabled(#cap, cap, ##__VA_ARGS__)

    // Program and vertex input.
    LC_INTS(GL_CURRENT_PROGRAM);
    LC_INTS(GL_VERTEX_ARRAY_BINDING);
    LC_INTS(GL_ELEMENT_ARRAY_BUFFER_BINDING);  // the bound (host's) VAO's
    for (int a = 0; a < kHostVaoAttributes; ++a) {
        for (GLenum pname : {GLenum(GL_VERTEX_ATTRIB_ARRAY_ENABLED), GLenum(GL_VERTEX_ATTRIB_ARRAY_BUFFER_BINDING)})
            rows.push_back({"host VAO attribute " + std::to_string(a) + " " + hex(pname), [a, pname](const HostGl& gl) {
                                GLint v = 0;
                                gl.GetVertexAttribiv(GLuint(a), pname, &v);
                                return Values{double(v)};
                            }});
    }
    for (int a = 0; a < limits.attributes; ++a)  // generic values are context state, not the VAO's
        rows.push_back({"GL_CURRENT_VERTEX_ATTRIB " + std::to_string(a), [a](const HostGl& gl) {
                            GLfloat v[4] = {};
                            gl.GetVertexAttribfv(GLuint(a), GL_CURRENT_VERTEX_ATTRIB, v);
                            return Values(v, v + 4);
                        }});

    // Buffer bindings, generic and indexed.
    LC_INTS(GL_ARRAY_BUFFER_BINDING);
    LC_INTS(GL_COPY_READ_BUFFER_BINDING);
    LC_INTS(GL_COPY_WRITE_BUFFER_BINDING);
    LC_INTS(GL_PIXEL_PACK_BUFFER_BINDING);
    LC_INTS(GL_PIXEL_UNPACK_BUFFER_BINDING);
    LC_INTS(GL_UNIFORM_BUFFER_BINDING);
    LC_INTS(GL_TRANSFORM_FEEDBACK_BINDING);
    LC_INTS(GL_TRANSFORM_FEEDBACK_BUFFER_BINDING);
    for (int i = 0; i < limits.uniform_buffers; ++i)
        rows.push_back({"GL_UNIFORM_BUFFER_BINDING[" + std::to_string(i) + "] (buffer, start, size)",
                        [i](const HostGl& gl) {
            GLint buffer = 0;
            GLint64 start = 0, size = 0;
            gl.GetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, GLuint(i), &buffer);
            gl.GetInteger64i_v(GL_UNIFORM_BUFFER_START, GLuint(i), &start);
            gl.GetInteger64i_v(GL_UNIFORM_BUFFER_SIZE, GLuint(i), &size);
            return Values{double(buffer), double(start), double(size)};
                        }});

    // Textures and samplers on every unit the host may use.
    LC_INTS(GL_ACTIVE_TEXTURE);
    for (int unit = 0; unit < limits.units; ++unit) {
        for (GLenum pname :
             {GLenum(GL_TEXTURE_BINDING_2D), GLenum(GL_TEXTURE_BINDING_CUBE_MAP), GLenum(GL_TEXTURE_BINDING_3D),
              GLenum(GL_TEXTURE_BINDING_2D_ARRAY), GLenum(GL_SAMPLER_BINDING)}) {
            const char* what = pname == GL_TEXTURE_BINDING_2D         ? "GL_TEXTURE_BINDING_2D"
                               : pname == GL_TEXTURE_BINDING_CUBE_MAP ? "GL_TEXTURE_BINDING_CUBE_MAP"
                               : pname == GL_TEXTURE_BINDING_3D       ? "GL_TEXTURE_BINDING_3D"
                               : pname == GL_TEXTURE_BINDING_2D_ARRAY ? "GL_TEXTURE_BINDING_2D_ARRAY"
                                                                      : "GL_SAMPLER_BINDING";
            rows.push_back({"unit " + std::to_string(unit) + " " + what, [unit, pname](const HostGl& gl) {
                                const GLint active = gl.integer(GL_ACTIVE_TEXTURE);
                                gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
                                const GLint value = gl.integer(pname);
                                gl.ActiveTexture(GLenum(active));
                                return Values{double(value)};
                            }});
        }
    }

    // Framebuffers and what they draw to and read from.
    LC_INTS(GL_RENDERBUFFER_BINDING);
    LC_INTS(GL_DRAW_FRAMEBUFFER_BINDING);
    LC_INTS(GL_READ_FRAMEBUFFER_BINDING);
    for (int i = 0; i < limits.draw_buffers; ++i)
        ints("GL_DRAW_BUFFER" + std::to_string(i), GLenum(GL_DRAW_BUFFER0 + i));
    LC_INTS(GL_READ_BUFFER);

    // Rasterisation and per-fragment state.
    LC_INTS(GL_VIEWPORT, 4);
    LC_INTS(GL_SCISSOR_BOX, 4);
    LC_ENABLED(GL_SCISSOR_TEST);
    LC_FLOATS(GL_COLOR_CLEAR_VALUE, 4);
    LC_FLOATS(GL_DEPTH_CLEAR_VALUE);
    LC_INTS(GL_STENCIL_CLEAR_VALUE);
    LC_FLOATS(GL_DEPTH_RANGE, 2);
    LC_ENABLED(GL_DEPTH_TEST, true);  // host: off, the module turns it on
    LC_INTS(GL_DEPTH_FUNC);
    LC_BOOLS(GL_DEPTH_WRITEMASK);
    LC_ENABLED(GL_BLEND);
    LC_INTS(GL_BLEND_SRC_RGB);
    LC_INTS(GL_BLEND_DST_RGB);
    LC_INTS(GL_BLEND_SRC_ALPHA);
    LC_INTS(GL_BLEND_DST_ALPHA);
    LC_INTS(GL_BLEND_EQUATION_RGB);
    LC_INTS(GL_BLEND_EQUATION_ALPHA);
    LC_FLOATS(GL_BLEND_COLOR, 4);
    LC_ENABLED(GL_CULL_FACE);
    LC_INTS(GL_CULL_FACE_MODE);
    LC_INTS(GL_FRONT_FACE);
    LC_ENABLED(GL_POLYGON_OFFSET_FILL);
    LC_FLOATS(GL_POLYGON_OFFSET_FACTOR);
    LC_FLOATS(GL_POLYGON_OFFSET_UNITS);
    LC_ENABLED(GL_STENCIL_TEST);
    LC_INTS(GL_STENCIL_FUNC);
    LC_INTS(GL_STENCIL_REF);
    LC_INTS(GL_STENCIL_VALUE_MASK);
    LC_INTS(GL_STENCIL_FAIL);
    LC_INTS(GL_STENCIL_PASS_DEPTH_FAIL);
    LC_INTS(GL_STENCIL_PASS_DEPTH_PASS);
    LC_INTS(GL_STENCIL_WRITEMASK);
    LC_INTS(GL_STENCIL_BACK_FUNC);
    LC_INTS(GL_STENCIL_BACK_REF);
    LC_INTS(GL_STENCIL_BACK_VALUE_MASK);
    LC_INTS(GL_STENCIL_BACK_FAIL);
    LC_INTS(GL_STENCIL_BACK_PASS_DEPTH_FAIL);
    LC_INTS(GL_STENCIL_BACK_PASS_DEPTH_PASS);
    LC_INTS(GL_STENCIL_BACK_WRITEMASK);
    LC_BOOLS(GL_COLOR_WRITEMASK, 4);
    LC_ENABLED(GL_DITHER);
    LC_ENABLED(GL_SAMPLE_COVERAGE);
    LC_FLOATS(GL_SAMPLE_COVERAGE_VALUE);
    LC_BOOLS(GL_SAMPLE_COVERAGE_INVERT);
    LC_ENABLED(GL_SAMPLE_ALPHA_TO_COVERAGE);
    LC_ENABLED(GL_RASTERIZER_DISCARD);
    LC_ENABLED(GL_PRIMITIVE_RESTART_FIXED_INDEX);
    rows.push_back({"GL_LINE_WIDTH",
                    [](const HostGl& gl) {
        GLfloat v = 0.0f;
        gl.GetFloatv(GL_LINE_WIDTH, &v);
        return Values{v};
                    },
                    limits.line_width_max < 2.0f});  // a driver without wide lines keeps 1

    // Pixel store.
    LC_INTS(GL_PACK_ALIGNMENT);
    LC_INTS(GL_PACK_ROW_LENGTH);
    LC_INTS(GL_PACK_SKIP_ROWS);
    LC_INTS(GL_PACK_SKIP_PIXELS);
    LC_INTS(GL_UNPACK_ALIGNMENT);
    LC_INTS(GL_UNPACK_ROW_LENGTH);
    LC_INTS(GL_UNPACK_IMAGE_HEIGHT);
    LC_INTS(GL_UNPACK_SKIP_ROWS);
    LC_INTS(GL_UNPACK_SKIP_PIXELS);
    LC_INTS(GL_UNPACK_SKIP_IMAGES);

    // Hints, and what only one kind of GL has.
    LC_INTS(GL_FRAGMENT_SHADER_DERIVATIVE_HINT);
    if (host.is_gles) LC_INTS(GL_GENERATE_MIPMAP_HINT);  // not in a desktop core profile
    if (!host.is_gles)
        enabled("GL_TEXTURE_CUBE_MAP_SEAMLESS", kTextureCubeMapSeamless, true);  // host: off, the module: on
#undef LC_INTS
#undef LC_FLOATS
#undef LC_BOOLS
#undef LC_ENABLED
    return rows;
}

struct Snapshot {
    std::vector<Values> values;

    static Snapshot take(const HostGl& gl, const std::vector<StateRow>& rows) {
        Snapshot s;
        for (const StateRow& row : rows) s.values.push_back(row.get(gl));
        return s;
    }
};

std::string text_of(const Values& values) {
    std::string text = "(";
    for (size_t i = 0; i < values.size(); ++i) {
        char number[32];
        std::snprintf(number, sizeof number, "%s%.9g", i ? ", " : "", values[i]);
        text += number;
    }
    return text + ")";
}

// One line per row whose value differs: "<prefix><row>: before -> after".
std::vector<std::string> differences(const std::vector<StateRow>& rows, const Snapshot& before, const Snapshot& after,
                                     const std::string& prefix) {
    std::vector<std::string> lines;
    for (size_t i = 0; i < rows.size(); ++i)
        if (before.values[i] != after.values[i])
            lines.push_back(prefix + rows[i].name + ": " + text_of(before.values[i]) + " -> " +
                            text_of(after.values[i]));
    return lines;
}

std::string joined(const std::vector<std::string>& lines) {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
}

// ---------------------------------------------------------------------------
// The host: its objects, and the odd values it sets before every call.
// ---------------------------------------------------------------------------

GLuint compile_and_link(const HostGl& gl) {
    const char* vs = "#version 300 es\nvoid main() { gl_Position = vec4(0.0); }\n";
    const char* fs = "#version 300 es\nprecision mediump float;\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n";
    const GLuint program = gl.CreateProgram();
    for (auto [type, source] : {std::pair{GLenum(GL_VERTEX_SHADER), vs}, std::pair{GLenum(GL_FRAGMENT_SHADER), fs}}) {
        const GLuint shader = gl.CreateShader(type);
        gl.ShaderSource(shader, 1, &source, nullptr);
        gl.CompileShader(shader);
        gl.AttachShader(program, shader);
        gl.DeleteShader(shader);
    }
    gl.LinkProgram(program);
    GLint linked = 0;
    gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
    return linked ? program : 0;
}

class HostGlState : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        if (IsSkipped() || HasFailure()) return;
        std::string missing;
        ASSERT_TRUE(host_.load(platform_, &missing)) << missing << " is missing";
        limits_ = Limits::of(host_);
        rows_ = state_table(host_, limits_);
    }

    void TearDown() override {
        if (platform_ && made_) {
            const HostGl& gl = host_;
            gl.DeleteProgram(program_);
            gl.DeleteVertexArrays(2, vaos_);
            gl.DeleteBuffers(GLsizei(std::size(buffers_)), buffers_);
            gl.DeleteTextures(GLsizei(textures_.size()), textures_.data());
            gl.DeleteSamplers(GLsizei(samplers_.size()), samplers_.data());
            gl.DeleteFramebuffers(2, framebuffers_);
            gl.DeleteRenderbuffers(GLsizei(std::size(renderbuffers_)), renderbuffers_);
            gl.DeleteTransformFeedbacks(1, &transform_feedback_);
        }
        GlTest::TearDown();
    }

    // The host's own objects, made once: a program, two VAOs (one to leave
    // bound, one to draw with lc_host_geometry), buffers for every binding
    // point, textures and samplers for every watched unit, and two complete
    // framebuffers (draw and read).
    void make_host_objects() {
        const HostGl& gl = host_;
        const GLint platforms_framebuffer = gl.integer(GL_FRAMEBUFFER_BINDING);
        program_ = compile_and_link(gl);
        ASSERT_NE(program_, 0u) << "the host's program";
        gl.GenBuffers(GLsizei(std::size(buffers_)), buffers_);
        const GLsizeiptr uniform_bytes = GLsizeiptr(limits_.uniform_alignment) * (limits_.uniform_buffers + 1) + 64;
        gl.BindBuffer(GL_UNIFORM_BUFFER, buffers_[kUniformRanges]);
        gl.BufferData(GL_UNIFORM_BUFFER, uniform_bytes, nullptr, GL_STATIC_DRAW);
        gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
        gl.GenVertexArrays(2, vaos_);
        gl.BindVertexArray(vaos_[kHostVao]);
        gl.BindBuffer(GL_ARRAY_BUFFER, buffers_[kVertexData]);
        gl.BufferData(GL_ARRAY_BUFFER, 256, nullptr, GL_STATIC_DRAW);
        for (int a = 0; a < kHostVaoAttributes; ++a) {
            gl.EnableVertexAttribArray(GLuint(a));
            gl.VertexAttribPointer(GLuint(a), 1 + a % 4, GL_FLOAT, GL_FALSE, 0, nullptr);
        }
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[kElements]);
        make_geometry_vao();
        gl.BindVertexArray(0);
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);

        textures_.resize(size_t(limits_.units) * 4);
        gl.GenTextures(GLsizei(textures_.size()), textures_.data());
        samplers_.resize(size_t(limits_.units));
        gl.GenSamplers(GLsizei(samplers_.size()), samplers_.data());

        gl.GenRenderbuffers(GLsizei(std::size(renderbuffers_)), renderbuffers_);
        for (int i = 0; i < 3; ++i) {
            gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i]);
            gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, GLsizei(kSize), GLsizei(kSize));
        }
        gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[3]);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, GLsizei(kSize), GLsizei(kSize));
        gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
        gl.GenFramebuffers(2, framebuffers_);
        // Draw: colour 0 and 1, depth and stencil (stencil bits, or GL clamps
        // the stencil reference values to 0); it draws to 1 (2.. hold nothing).
        gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffers_[0]);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, renderbuffers_[1]);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[3]);
        EXPECT_EQ(gl.CheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE)) << "host draw FBO";
        // Read: colour 1 only, read from attachment 1.
        gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffers_[1]);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, renderbuffers_[2]);
        gl.BindFramebuffer(GL_FRAMEBUFFER, GLuint(platforms_framebuffer));
        gl.GenTransformFeedbacks(1, &transform_feedback_);
        made_ = true;
        ASSERT_EQ(gl.GetError(), GLenum(GL_NO_ERROR)) << "making the host's objects";
    }

    // A triangle of the host's for lc_host_geometry draws, indexed by uint16.
    void make_geometry_vao() {
        const HostGl& gl = host_;
        const float vertices[] = {0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1};  // position, normal
        const uint16_t indices[] = {0, 1, 2};
        gl.BindVertexArray(vaos_[kGeometryVao]);
        gl.BindBuffer(GL_ARRAY_BUFFER, buffers_[kGeometryVertices]);
        gl.BufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STATIC_DRAW);
        gl.EnableVertexAttribArray(LC_ATTRIB_POSITION);
        gl.VertexAttribPointer(LC_ATTRIB_POSITION, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
        gl.EnableVertexAttribArray(LC_ATTRIB_NORMAL);
        gl.VertexAttribPointer(LC_ATTRIB_NORMAL, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<const void*>(12));
        gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers_[kGeometryIndices]);
        gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof indices, indices, GL_STATIC_DRAW);
    }

    // Odd values everywhere, each unlike both GL's default and what the
    // module sets (except the rows marked sentinel_is_default). Idempotent:
    // set again before every call.
    void set_sentinel_state() {
        const HostGl& gl = host_;
        gl.UseProgram(program_);
        gl.BindVertexArray(vaos_[kHostVao]);
        for (int a = 0; a < limits_.attributes; ++a) gl.VertexAttrib4f(GLuint(a), 0.5f + float(a), -2.0f, 3.25f, 7.0f);

        gl.BindBuffer(GL_ARRAY_BUFFER, buffers_[kArray]);
        gl.BindBuffer(GL_COPY_READ_BUFFER, buffers_[kCopyRead]);
        gl.BindBuffer(GL_COPY_WRITE_BUFFER, buffers_[kCopyWrite]);
        gl.BindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[kPack]);
        gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, buffers_[kUnpack]);
        gl.BindTransformFeedback(GL_TRANSFORM_FEEDBACK, transform_feedback_);
        gl.BindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, buffers_[kTransformFeedback]);
        for (int i = 0; i < limits_.uniform_buffers; ++i)  // each point its own range of one buffer
            gl.BindBufferRange(GL_UNIFORM_BUFFER, GLuint(i), buffers_[kUniformRanges],
                               GLintptr(limits_.uniform_alignment) * (i + 1), 16 + 4 * (i % 4));
        gl.BindBuffer(GL_UNIFORM_BUFFER, buffers_[kUniformGeneric]);  // after the ranges, which set it too

        for (int unit = 0; unit < limits_.units; ++unit) {
            gl.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
            gl.BindTexture(GL_TEXTURE_2D, textures_[size_t(unit) * 4 + 0]);
            gl.BindTexture(GL_TEXTURE_CUBE_MAP, textures_[size_t(unit) * 4 + 1]);
            gl.BindTexture(GL_TEXTURE_3D, textures_[size_t(unit) * 4 + 2]);
            gl.BindTexture(GL_TEXTURE_2D_ARRAY, textures_[size_t(unit) * 4 + 3]);
            gl.BindSampler(GLuint(unit), samplers_[size_t(unit)]);
        }
        gl.ActiveTexture(GLenum(GL_TEXTURE0 + std::min(5, limits_.units - 1)));

        gl.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[2]);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffers_[0]);
        std::vector<GLenum> draw_buffers(size_t(limits_.draw_buffers), GL_NONE);
        for (int i = 1; i < limits_.draw_buffers; ++i) draw_buffers[size_t(i)] = GLenum(GL_COLOR_ATTACHMENT0 + i);
        gl.DrawBuffers(GLsizei(draw_buffers.size()), draw_buffers.data());  // NONE, 1, 2, ...: not the default
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers_[1]);
        gl.ReadBuffer(GL_COLOR_ATTACHMENT1);

        gl.Viewport(3, 5, 40, 50);
        gl.Scissor(1, 2, 3, 4);
        gl.Enable(GL_SCISSOR_TEST);
        gl.ClearColor(0.125f, 0.25f, 0.375f, 0.5f);
        gl.ClearDepthf(0.625f);
        gl.ClearStencil(0x5A);
        gl.DepthRangef(0.25f, 0.75f);
        gl.Disable(GL_DEPTH_TEST);
        gl.DepthFunc(GL_GREATER);
        gl.DepthMask(GL_FALSE);
        gl.Enable(GL_BLEND);
        gl.BlendFuncSeparate(GL_SRC_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_CONSTANT_COLOR);
        gl.BlendEquationSeparate(GL_FUNC_SUBTRACT, GL_MAX);
        gl.BlendColor(0.1f, 0.2f, 0.3f, 0.4f);
        gl.Enable(GL_CULL_FACE);
        gl.CullFace(GL_FRONT);
        gl.FrontFace(GL_CW);
        gl.Enable(GL_POLYGON_OFFSET_FILL);
        gl.PolygonOffset(1.5f, 3.0f);
        gl.Enable(GL_STENCIL_TEST);
        gl.StencilFuncSeparate(GL_FRONT, GL_LESS, 3, 0x0F);
        gl.StencilFuncSeparate(GL_BACK, GL_GEQUAL, 5, 0xF0);
        gl.StencilOpSeparate(GL_FRONT, GL_INCR, GL_DECR, GL_INVERT);
        gl.StencilOpSeparate(GL_BACK, GL_REPLACE, GL_INCR_WRAP, GL_DECR_WRAP);
        gl.StencilMaskSeparate(GL_FRONT, 0x33);
        gl.StencilMaskSeparate(GL_BACK, 0xCC);
        gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
        gl.Disable(GL_DITHER);
        gl.Enable(GL_SAMPLE_COVERAGE);
        gl.SampleCoverage(0.5f, GL_TRUE);
        gl.Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);
        gl.Enable(GL_RASTERIZER_DISCARD);
        gl.Enable(GL_PRIMITIVE_RESTART_FIXED_INDEX);
        if (limits_.line_width_max >= 2.0f) gl.LineWidth(2.0f);

        gl.PixelStorei(GL_PACK_ALIGNMENT, 2);
        gl.PixelStorei(GL_PACK_ROW_LENGTH, 7);
        gl.PixelStorei(GL_PACK_SKIP_ROWS, 1);
        gl.PixelStorei(GL_PACK_SKIP_PIXELS, 2);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 8);
        gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 5);
        gl.PixelStorei(GL_UNPACK_IMAGE_HEIGHT, 9);
        gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 3);
        gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
        gl.PixelStorei(GL_UNPACK_SKIP_IMAGES, 2);

        gl.Hint(GL_FRAGMENT_SHADER_DERIVATIVE_HINT, GL_NICEST);
        if (gl.is_gles) gl.Hint(GL_GENERATE_MIPMAP_HINT, GL_NICEST);
        if (!gl.is_gles) gl.Disable(kTextureCubeMapSeamless);  // the module turns it on
        const GLenum error = gl.GetError();
        EXPECT_EQ(error, GLenum(GL_NO_ERROR)) << "setting the host's state: " << hex(error);
    }

    // Runs `call` (named `name`) with the sentinels set before it and records
    // every state value it changed in changes_.
    template <typename Call>
    void kept(const std::string& name, Call&& call) {
        set_sentinel_state();
        const Snapshot before = Snapshot::take(host_, rows_);
        call();
        const Snapshot after = Snapshot::take(host_, rows_);
        for (std::string& line : differences(rows_, before, after, name + " changed "))
            changes_.push_back(std::move(line));
        ++calls_;
    }

    // A changed value of `state` after `name` (for the named regression cases).
    bool changed(const std::string& name, const std::string& state) const {
        const std::string prefix = name + " changed " + state + ":";
        return std::any_of(changes_.begin(), changes_.end(),
                           [&](const std::string& line) { return line.rfind(prefix, 0) == 0; });
    }

    // A small indexed, textured mesh away from the light: a square in z = 0.
    lc_mesh make_square() {
        const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
        const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
        const float texcoords[] = {0, 0, 1, 0, 1, 1, 0, 1};
        const uint32_t indices[] = {0, 1, 2, 0, 2, 3};
        lc_mesh_desc desc{};
        desc.positions = positions;
        desc.normals = normals;
        desc.texcoords = texcoords;
        desc.vertex_count = 4;
        desc.indices = indices;
        desc.index_count = 6;
        desc.label = "square";
        lc_mesh mesh{0};
        EXPECT_EQ(lc_mesh_create(ctx_, &desc, &mesh), LC_OK) << log_.errors();
        return mesh;
    }

    // A cubemap of `format` and `mips` whose faces are all one colour.
    // A new cubemap of `format` and `mips` (flags: lc_cubemap_flags), or with
    // `resupply`, that cubemap's pixels given again (lc_cubemap_resupply).
    lc_cubemap make_cubemap(lc_pixel_format format, lc_mip_mode mips, uint32_t size = 8, uint32_t flags = 0,
                            lc_cubemap resupply = {0}) {
        const size_t texel_bytes = format == LC_FORMAT_RGBA16F ? 8 : 4;
        std::vector<uint8_t> texels(size_t(size) * size * texel_bytes, 0x3C);  // 0x3C3C: half 1.06, RGBA8 60
        lc_cubemap_desc desc{};
        for (auto& face : desc.faces) face = lc_image{size, size, texels.data()};
        desc.format = format;
        desc.mips = mips;
        desc.flags = flags;
        if (resupply.id) {
            EXPECT_EQ(lc_cubemap_resupply(ctx_, resupply, &desc), LC_OK) << log_.errors();
            return resupply;
        }
        lc_cubemap cubemap{0};
        EXPECT_EQ(lc_cubemap_create(ctx_, &desc, &cubemap), LC_OK) << log_.errors();
        return cubemap;
    }

    // Six 4x4 PNG faces for lc_cubemap_load, and the folder for saves.
    std::filesystem::path output_folder() {
        const std::filesystem::path folder = std::filesystem::path(LC_TEST_OUTPUT_DIR) / current_test_file_name();
        std::filesystem::create_directories(folder);
        return folder;
    }
    std::vector<std::string> write_face_files() {
        std::vector<std::string> paths;
        const std::vector<uint8_t> texels(4 * 4 * 4, 128);
        for (int f = 0; f < 6; ++f) {
            paths.push_back((output_folder() / ("face" + std::to_string(f) + ".png")).string());
            lc_platform_write_png(paths.back().c_str(), 4, 4, texels.data());
        }
        return paths;
    }

    // Every public entry point that touches GL, each one its own kept() step
    // and lc_draw once per effect and variant family.
    void call_every_gl_entry_point();

    HostGl host_;
    Limits limits_;
    std::vector<StateRow> rows_;
    std::vector<std::string> changes_;  // "<call> changed <state>: before -> after"
    int calls_ = 0;

    enum Buffer {
        kArray,
        kElements,
        kCopyRead,
        kCopyWrite,
        kPack,
        kUnpack,
        kTransformFeedback,
        kUniformGeneric,
        kUniformRanges,
        kVertexData,
        kGeometryVertices,
        kGeometryIndices,
        kBufferCount
    };
    enum Vao { kHostVao, kGeometryVao };
    bool made_ = false;
    GLuint program_ = 0, vaos_[2] = {}, buffers_[kBufferCount] = {}, framebuffers_[2] = {}, renderbuffers_[4] = {},
           transform_feedback_ = 0;
    std::vector<GLuint> textures_, samplers_;
};

// A kept() step the control below names.
constexpr const char* kDeferredFirstStep = "lc_cubemap_update_step (a deferred bake's first, one face)";

void HostGlState::call_every_gl_entry_point() {
    const HostGl& gl = host_;
    MirrorSphere scene;
    kept("create_mirror_sphere (lc_mesh_create, lc_cubemap_create, lc_probe_create)",
         [&] { ASSERT_EQ(create_mirror_sphere(ctx_, &scene, 8), LC_OK) << log_.errors(); });
    ASSERT_FALSE(HasFatalFailure());
    lc_mesh square{0};
    kept("lc_mesh_create (indexed, texcoords)", [&] { square = make_square(); });

    // Cubemaps of every kind the module makes.
    lc_cubemap mipped{0}, filtered{0}, half{0};
    kept("lc_cubemap_create (RGBA8, LC_MIPS_GENERATE)",
         [&] { mipped = make_cubemap(LC_FORMAT_RGBA8, LC_MIPS_GENERATE); });
    kept("lc_cubemap_create (RGBA8, LC_MIPS_FILTERED)",
         [&] { filtered = make_cubemap(LC_FORMAT_RGBA8, LC_MIPS_FILTERED); });
    kept("lc_cubemap_create (RGBA16F)", [&] { half = make_cubemap(LC_FORMAT_RGBA16F, LC_MIPS_NONE); });
    lc_cubemap no_copy{0};
    kept("lc_cubemap_create (LC_CUBEMAP_NO_CPU_COPY)",
         [&] { no_copy = make_cubemap(LC_FORMAT_RGBA8, LC_MIPS_GENERATE, 8, LC_CUBEMAP_NO_CPU_COPY); });
    kept("lc_cubemap_resupply",
         [&] { make_cubemap(LC_FORMAT_RGBA8, LC_MIPS_GENERATE, 8, LC_CUBEMAP_NO_CPU_COPY, no_copy); });
    const std::vector<std::string> paths = write_face_files();
    lc_cubemap loaded{0};
    kept("lc_cubemap_load", [&] {
        lc_cubemap_file_desc desc{};
        for (int f = 0; f < 6; ++f) desc.face_paths[f] = paths[size_t(f)].c_str();
        desc.mips = LC_MIPS_GENERATE;
        ASSERT_EQ(lc_cubemap_load(ctx_, &desc, &loaded), LC_OK) << log_.errors();
    });
    const std::string ktx_path = (output_folder() / "saved.ktx").string();
    kept("lc_cubemap_save_ktx", [&] {
        lc_ktx_save_desc desc{};
        desc.path = ktx_path.c_str();
        ASSERT_EQ(lc_cubemap_save_ktx(ctx_, mipped, &desc), LC_OK) << log_.errors();
    });
    lc_cubemap from_ktx{0};
    kept("lc_cubemap_load_ktx", [&] {
        lc_ktx_load_desc desc{};
        desc.path = ktx_path.c_str();
        ASSERT_EQ(lc_cubemap_load_ktx(ctx_, &desc, &from_ktx), LC_OK) << log_.errors();
    });
    const std::string png_prefix = (output_folder() / "saved").string();
    kept("lc_cubemap_save_png_faces",
         [&] { ASSERT_EQ(lc_cubemap_save_png_faces(ctx_, mipped, png_prefix.c_str()), LC_OK) << log_.errors(); });
    uint32_t hosts_cubemap = 0;  // the module's texture, imported as if it were the host's
    kept("lc_cubemap_gl_texture", [&] { ASSERT_EQ(lc_cubemap_gl_texture(ctx_, loaded, &hosts_cubemap), LC_OK); });
    lc_cubemap imported{0};
    kept("lc_cubemap_import", [&] {
        lc_cubemap_import_desc desc{};
        desc.gl_texture = hosts_cubemap;
        desc.size = 4;
        desc.mip_levels = 3;
        ASSERT_EQ(lc_cubemap_import(ctx_, &desc, &imported), LC_OK) << log_.errors();
    });
    kept("lc_cubemap_set_import",
         [&] { ASSERT_EQ(lc_cubemap_set_import(ctx_, imported, hosts_cubemap), LC_OK) << log_.errors(); });

    lc_texture texture{0};
    kept("lc_texture_create (LC_MIPS_GENERATE)", [&] {
        const std::vector<uint8_t> texels(8 * 8 * 4, 200);
        lc_texture_desc desc{};
        desc.image = lc_image{8, 8, texels.data()};
        desc.mips = LC_MIPS_GENERATE;
        ASSERT_EQ(lc_texture_create(ctx_, &desc, &texture), LC_OK) << log_.errors();
    });

    lc_probe_desc box{};
    box.cubemap = filtered;
    box.proxy = LC_PROXY_BOX;
    for (int i = 0; i < 3; ++i) {
        box.box_min[i] = -4.0f;
        box.box_max[i] = 4.0f;
    }
    lc_probe box_probe{0}, imported_probe{0};
    kept("lc_probe_create (box)", [&] { ASSERT_EQ(lc_probe_create(ctx_, &box, &box_probe), LC_OK) << log_.errors(); });
    kept("lc_probe_update", [&] {
        box.box_max[1] = 5.0f;
        ASSERT_EQ(lc_probe_update(ctx_, box_probe, &box), LC_OK) << log_.errors();
    });
    // Four probes with influences, for a draw that blends them (units 4-7).
    lc_probe blended[LC_MAX_BLENDED_PROBES] = {};
    kept("lc_probe_create (four with influences)", [&] {
        lc_probe_desc d = box;
        d.influence.shape = LC_INFLUENCE_BOX;
        for (int i = 0; i < 3; ++i) {
            d.influence.box_min[i] = -4.0f;
            d.influence.box_max[i] = 4.0f;
        }
        d.influence.blend_distance[0] = 1.0f;
        for (lc_probe& p : blended) ASSERT_EQ(lc_probe_create(ctx_, &d, &p), LC_OK) << log_.errors();
    });
    kept("lc_probe_create (imported cubemap)", [&] {
        lc_probe_desc desc{};
        desc.cubemap = imported;
        ASSERT_EQ(lc_probe_create(ctx_, &desc, &imported_probe), LC_OK) << log_.errors();
    });

    lc_light_desc light_desc{};
    light_desc.position[0] = light_desc.position[1] = light_desc.position[2] = 10.0f;
    light_desc.shadow_probe = box_probe;
    light_desc.shadow_map_size = 64;
    light_desc.shadow_map_taps = 16;
    lc_light light{0};
    kept("lc_light_create (shadow map)",
         [&] { ASSERT_EQ(lc_light_create(ctx_, &light_desc, &light), LC_OK) << log_.errors(); });
    lc_shadow_caster casters[2] = {};
    casters[0].mesh = scene.mesh;
    casters[1].mesh = square;
    kept("lc_light_render_shadow_map (two casters)",
         [&] { ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, casters, 2), LC_OK) << log_.errors(); });
    kept("lc_light_render_shadow_map (no casters)",
         [&] { ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, nullptr, 0), LC_OK) << log_.errors(); });
    kept("lc_light_render_shadow_map (again, two casters)",
         [&] { ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, casters, 2), LC_OK) << log_.errors(); });
    // The GPU mip filter, not public yet: under the guard its caller opens.
    GLuint cube = 0;
    gl.GenTextures(1, &cube);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, cube);
    gl.TexStorage2D(GL_TEXTURE_CUBE_MAP, 4, GL_RGBA8, 8, 8);
    kept("build_filtered_mips_on_gpu (under its caller's guard)", [&] {
        auto saved = ctx_->guard("gl_state_test", lc::detail::kGpuMipsStateGroups, lc::detail::kGpuMipsTextureUnits,
                                 lc_context::kGuardWatchesOutOfMemory);
        ASSERT_EQ(lc::detail::build_filtered_mips_on_gpu(ctx_, cube, 8, LC_FORMAT_RGBA8, 4, "gl_state_test", "cube"),
                  LC_OK)
            << log_.errors();
    });
    gl.DeleteTextures(1, &cube);
    uint32_t shadow_texture = 0;
    kept("lc_light_shadow_map_texture",
         [&] { ASSERT_EQ(lc_light_shadow_map_texture(ctx_, light, &shadow_texture), LC_OK) << log_.errors(); });
    kept("lc_light_set_position", [&] {
        const float position[3] = {9.0f, 11.0f, 10.0f};
        ASSERT_EQ(lc_light_set_position(ctx_, light, position), LC_OK) << log_.errors();
    });

    // lc_draw: every effect, each family of variants.
    auto draw = [&](const std::string& what, lc_draw_desc desc) {
        kept("lc_draw (" + what + ")",
             [&] { ASSERT_EQ(lc_draw(ctx_, &desc), LC_OK) << what << ": " << log_.errors(); });
    };
    lc_draw_desc base = scene.draw;
    base.material.environment = lc_probe{0};
    base.material.reflectivity = 0.0f;
    base.material.base_color[0] = 0.5f;
    // lc_prepare builds programs no draw has built yet (it binds each once).
    kept("lc_prepare (base colour; lit, both shadows)", [&] {
        lc_draw_desc prepared[2] = {base, base};
        prepared[1].light = light;
        ASSERT_EQ(lc_prepare(ctx_, prepared, 2), LC_OK) << log_.errors();
    });
    draw("base colour", base);
    lc_draw_desc textured = base;
    textured.mesh = square;
    textured.material.base_texture = texture;
    draw("base texture", textured);
    draw("infinite reflection", scene.draw);
    lc_draw_desc boxed = scene.draw;
    boxed.material.environment = box_probe;
    boxed.material.roughness = 0.5f;
    draw("box reflection, per fragment, rough", boxed);
    boxed.material.correction = LC_CORRECTION_PER_VERTEX;
    draw("box reflection, per vertex", boxed);
    lc_draw_desc refraction = boxed;
    refraction.material.correction = LC_CORRECTION_PER_FRAGMENT;
    refraction.material.ior = 1.33f;
    draw("refraction, Schlick", refraction);
    refraction.material.fresnel = LC_FRESNEL_NONE;
    draw("refraction, no Fresnel", refraction);
    lc_draw_desc solid = refraction;
    solid.material.roughness = 0.0f;
    solid.material.solid = LC_SOLID_BACK_FACES;  // a pre-pass into the module's own target
    solid.material.thickness = 2.0f;
    solid.material.dispersion = 0.5f;
    draw("solid glass, back faces, dispersion", solid);
    solid.material.solid = LC_SOLID_SPHERE;
    draw("solid glass, sphere model", solid);
    lc_draw_desc see_through = textured;
    see_through.material.transparency = 0.5f;
    see_through.material.double_sided = 1;
    draw("transparent, double-sided", see_through);
    lc_draw_desc imported_draw = scene.draw;
    imported_draw.material.environment = imported_probe;
    draw("imported cubemap", imported_draw);
    lc_draw_desc lit = refraction;
    lit.material.base_texture = texture;
    lit.mesh = square;
    lit.light = light;
    lit.ambient[0] = lit.ambient[1] = lit.ambient[2] = 0.2f;
    draw("lit, both shadows, every unit", lit);
    lc_draw_desc lit_blended = lit;
    lit_blended.material.environment = scene.draw.material.environment;  // the fallback: an infinite probe
    lit_blended.material.blending = LC_BLENDING_INFLUENCES;
    std::copy_n(blended, LC_MAX_BLENDED_PROBES, lit_blended.blend_probes);
    draw("lit, both shadows, four blended probes, every unit", lit_blended);
    lit.shadows = LC_SHADOWS_NO_CUBEMAP;
    draw("lit, shadow map only", lit);
    lit.shadows = LC_SHADOWS_NO_SHADOW_MAP;
    draw("lit, cubemap shadows only", lit);
    light_desc.radius = 0.25f;
    light_desc.shadow_map_size = 32;
    kept("lc_light_update (area light, new map size)",
         [&] { ASSERT_EQ(lc_light_update(ctx_, light, &light_desc), LC_OK) << log_.errors(); });
    lit.shadows = 0;
    draw("lit, area light, empty shadow map", lit);
    lc_draw_desc hosts = base;
    hosts.mesh = lc_mesh{0};
    hosts.host_geometry = lc_host_geometry{vaos_[kGeometryVao], 3, LC_INDEX_UINT16};
    draw("host geometry, uint16 indices", hosts);
    hosts.host_geometry.index_type = LC_INDEX_NONE;
    draw("host geometry, no indices", hosts);

    // The program-binary cache: every program built so far, out and (below,
    // into a second context) back in; where the driver lists no binary
    // format, save's refusal and load's no-op.
    std::vector<uint8_t> blob;
    kept("lc_program_cache_save", [&] {
        size_t size = 0;
        const lc_result r = lc_program_cache_save(ctx_, nullptr, 0, &size);
        ASSERT_TRUE(r == LC_OK || r == LC_ERROR_UNSUPPORTED) << log_.errors();
        blob.resize(r == LC_OK ? size : 64, 0x5A);
        if (r == LC_OK) ASSERT_EQ(lc_program_cache_save(ctx_, blob.data(), blob.size(), &size), LC_OK);
        log_.clear();
    });
    kept("lc_context_get_stats", [&] {
        lc_context_stats stats{};
        ASSERT_EQ(lc_context_get_stats(ctx_, &stats), LC_OK);
    });

    // A pass: one save at lc_begin, one restore at lc_end, a shadow map and
    // draws of every unit count in between.
    kept("lc_begin, draws, a shadow map, more draws, lc_end", [&] {
        ASSERT_EQ(lc_begin(ctx_), LC_OK) << log_.errors();
        for (const lc_draw_desc& d : {base, textured, boxed, lit}) ASSERT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
        ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, casters, 2), LC_OK) << log_.errors();
        for (const lc_draw_desc& d : {lit, hosts, refraction, lit_blended})
            ASSERT_EQ(lc_draw(ctx_, &d), LC_OK) << log_.errors();
        ASSERT_EQ(lc_end(ctx_), LC_OK) << log_.errors();
    });

    // Bakes: the module's items, the host's callback, both.
    lc_bake_item items[2] = {};
    items[0].mesh = scene.mesh;
    items[1].mesh = square;
    items[1].material.base_texture = texture;
    lc_bake_desc bake{};
    bake.size = 16;
    bake.items = items;
    bake.item_count = 2;
    bake.mips = LC_MIPS_GENERATE;
    bake.background[0] = 0.75f;
    lc_cubemap baked[6] = {};
    kept("lc_cubemap_bake (items, RGBA8)",
         [&] { ASSERT_EQ(lc_cubemap_bake(ctx_, &bake, &baked[0]), LC_OK) << log_.errors(); });
    // The host's callback leaves odd state of its own behind, all of it
    // state the header lists (it may change any of that).
    struct Callback {
        const HostGl* gl;
        GLuint renderbuffer;
    } callback{&gl, renderbuffers_[0]};
    bake.draw_user = &callback;
    bake.draw_face = [](lc_cube_face, const float*, const float*, void* user) {
        const Callback& c = *static_cast<const Callback*>(user);
        c.gl->Disable(GL_BLEND);
        c.gl->Viewport(0, 0, 1, 1);
        c.gl->UseProgram(0);
        c.gl->ActiveTexture(GL_TEXTURE1);
        c.gl->ClearColor(1.0f, 0.0f, 1.0f, 1.0f);
        c.gl->ClearDepthf(0.0f);
        c.gl->BindRenderbuffer(GL_RENDERBUFFER, c.renderbuffer);
        c.gl->BindBuffer(GL_UNIFORM_BUFFER, 0);
    };
    bake.format = LC_FORMAT_RGBA16F;
    bake.mips = LC_MIPS_FILTERED;
    kept("lc_cubemap_bake (items and callback, RGBA16F, filtered)",
         [&] { ASSERT_EQ(lc_cubemap_bake(ctx_, &bake, &baked[1]), LC_OK) << log_.errors(); });
    bake.items = nullptr;
    bake.item_count = 0;
    bake.format = LC_FORMAT_RGBA8;
    bake.mips = LC_MIPS_NONE;
    kept("lc_cubemap_bake (callback only)",
         [&] { ASSERT_EQ(lc_cubemap_bake(ctx_, &bake, &baked[2]), LC_OK) << log_.errors(); });
    // On the GPU: rendered into the texture, glGenerateMipmap, and the read-back of every level.
    bake.items = items;
    bake.item_count = 2;
    bake.mips = LC_MIPS_GENERATE;
    bake.flags = LC_BAKE_ON_GPU;
    kept("lc_cubemap_bake (on the GPU, box mips)",
         [&] { ASSERT_EQ(lc_cubemap_bake(ctx_, &bake, &baked[3]), LC_OK) << log_.errors(); });
    bake.flags = LC_BAKE_ON_GPU | LC_BAKE_KEEP_CPU_COPY;
    kept("lc_cubemap_bake (on the GPU, with its CPU copy)",
         [&] { ASSERT_EQ(lc_cubemap_bake(ctx_, &bake, &baked[4]), LC_OK) << log_.errors(); });
    bake.flags = LC_BAKE_ON_GPU;
    bake.position[0] = 0.25f;
    items[0].light = light;  // lit: the light's block, its shadow probe's cubemap and its shadow map
    kept("lc_cubemap_bake (a lit item)", [&] {
        lc_cubemap lit_bake{0};
        ASSERT_EQ(lc_cubemap_bake(ctx_, &bake, &lit_bake), LC_OK) << log_.errors();
        ASSERT_EQ(lc_cubemap_destroy(ctx_, lit_bake), LC_OK);
    });
    kept("lc_cubemap_update_begin + lc_cubemap_update_step (first and last, a lit item)", [&] {
        ASSERT_EQ(lc_cubemap_update_begin(ctx_, baked[3], &bake), LC_OK) << log_.errors();
        const lc_update_budget budget{5, 0};
        int complete = 0;
        ASSERT_EQ(lc_cubemap_update_step(ctx_, baked[3], &budget, &complete), LC_OK) << log_.errors();
        ASSERT_EQ(lc_cubemap_update_step(ctx_, baked[3], &budget, &complete), LC_OK) << log_.errors();
        ASSERT_EQ(complete, 1);
    });
    // Deferred: nothing drawn at the bake; its first step makes the texture
    // and its target, and draws a face (a lit item too).
    bake.flags = LC_BAKE_ON_GPU | LC_BAKE_DEFERRED;
    kept("lc_cubemap_bake (LC_BAKE_DEFERRED)",
         [&] { ASSERT_EQ(lc_cubemap_bake(ctx_, &bake, &baked[5]), LC_OK) << log_.errors(); });
    kept(kDeferredFirstStep, [&] {
        const lc_update_budget one_face{1, 0};
        int complete = 1;
        ASSERT_EQ(lc_cubemap_update_step(ctx_, baked[5], &one_face, &complete), LC_OK) << log_.errors();
        ASSERT_EQ(complete, 0);
    });
    items[0].light = lc_light{0};
    bake.flags = 0;

    // Rejected calls leave the state alone too (each logs its one line).
    kept("lc_light_render_shadow_map (rejected: NaN model)", [&] {
        lc_shadow_caster bad = casters[0];
        bad.model[0] = std::numeric_limits<float>::quiet_NaN();
        ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, &bad, 1), LC_ERROR_INVALID_ARGUMENT);
        log_.clear();
    });
    kept("lc_draw (rejected: stale texture)", [&] {
        lc_draw_desc stale = textured;
        stale.material.base_texture = lc_texture{texture.id ^ 0x10000u};
        ASSERT_EQ(lc_draw(ctx_, &stale), LC_ERROR_INVALID_HANDLE);
        log_.clear();
    });

    // Context loss and a second context on the same GL context.
    kept("lc_context_lost", [&] { ASSERT_EQ(lc_context_lost(ctx_), LC_OK); });
    kept("lc_context_set_loader",
         [&] { ASSERT_EQ(lc_context_set_loader(ctx_, lc_platform_get_proc_address, platform_), LC_OK); });
    kept("lc_context_restored", [&] { ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors(); });
    kept("lc_cubemap_set_import (after the loss)",
         [&] { ASSERT_EQ(lc_cubemap_set_import(ctx_, imported, hosts_cubemap), LC_OK) << log_.errors(); });
    kept("lc_cubemap_resupply (after the loss)",
         [&] { make_cubemap(LC_FORMAT_RGBA8, LC_MIPS_GENERATE, 8, LC_CUBEMAP_NO_CPU_COPY, no_copy); });
    draw("lit, after the loss", lit);
    kept("lc_light_render_shadow_map (after the loss)",
         [&] { ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, casters, 2), LC_OK) << log_.errors(); });
    lc_context* second = nullptr;
    kept("lc_context_create (a second one)", [&] {
        lc_context_desc desc{};
        desc.get_proc_address = lc_platform_get_proc_address;
        desc.loader_user = platform_;
        desc.log = LogCapture::callback;
        desc.log_user = &log_;
        ASSERT_EQ(lc_context_create(&desc, &second), LC_OK) << log_.errors();
    });
    kept("lc_program_cache_load (second context)", [&] {
        uint32_t loaded = 0;
        ASSERT_EQ(lc_program_cache_load(second, blob.data(), blob.size(), &loaded), LC_OK) << log_.errors();
        log_.clear();
    });
    kept("lc_mesh_create (second context)", [&] {
        std::swap(ctx_, second);
        make_square();
        std::swap(ctx_, second);
    });
    kept("lc_context_destroy (with a mesh)", [&] { lc_context_destroy(second); });

    // Everything goes, in an order that deletes what draws used last.
    for (lc_cubemap c : baked)
        kept("lc_cubemap_destroy (baked)", [&] { ASSERT_EQ(lc_cubemap_destroy(ctx_, c), LC_OK); });
    kept("lc_light_destroy", [&] { ASSERT_EQ(lc_light_destroy(ctx_, light), LC_OK); });
    kept("lc_probe_destroy", [&] { ASSERT_EQ(lc_probe_destroy(ctx_, box_probe), LC_OK); });
    kept("lc_probe_destroy (imported)", [&] { ASSERT_EQ(lc_probe_destroy(ctx_, imported_probe), LC_OK); });
    kept("lc_cubemap_destroy (imported)", [&] { ASSERT_EQ(lc_cubemap_destroy(ctx_, imported), LC_OK); });
    for (lc_cubemap c : {mipped, filtered, half, loaded, from_ktx})
        kept("lc_cubemap_destroy", [&] { ASSERT_EQ(lc_cubemap_destroy(ctx_, c), LC_OK); });
    kept("lc_texture_destroy", [&] { ASSERT_EQ(lc_texture_destroy(ctx_, texture), LC_OK); });
    kept("lc_mesh_destroy", [&] { ASSERT_EQ(lc_mesh_destroy(ctx_, square), LC_OK); });
    kept("lc_probe_destroy (sphere's)", [&] { ASSERT_EQ(lc_probe_destroy(ctx_, scene.probe), LC_OK); });
    kept("lc_mesh_destroy (sphere)", [&] { ASSERT_EQ(lc_mesh_destroy(ctx_, scene.mesh), LC_OK); });
    kept("lc_cubemap_destroy (sphere's)", [&] { ASSERT_EQ(lc_cubemap_destroy(ctx_, scene.cubemap), LC_OK); });
}

// The sentinels are worth something only where they differ from GL's
// defaults (a value left at its default cannot show a call that resets it).
TEST_P(HostGlState, EverySentinelDiffersFromTheDefault) {
    ASSERT_TRUE(make_context());
    const Snapshot defaults = Snapshot::take(host_, rows_);
    make_host_objects();
    set_sentinel_state();
    const Snapshot sentinels = Snapshot::take(host_, rows_);
    std::vector<std::string> same;
    for (size_t i = 0; i < rows_.size(); ++i)
        if (!rows_[i].sentinel_is_default && defaults.values[i] == sentinels.values[i]) same.push_back(rows_[i].name);
    EXPECT_TRUE(same.empty()) << "left at the default:\n" << joined(same);
    EXPECT_GT(rows_.size(), 250u) << "the table watches " << limits_.units << " texture units and "
                                  << limits_.uniform_buffers << " uniform-buffer points";
}

TEST_P(HostGlState, EveryStateIsKeptByEveryCall) {
    ASSERT_TRUE(make_context());
    make_host_objects();
    call_every_gl_entry_point();
    EXPECT_GT(calls_, 60);
    EXPECT_TRUE(changes_.empty()) << changes_.size() << " changes:\n" << joined(changes_);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << "GL errors under the host's odd state: " << log_.errors();
}

// The module's own passes draw into its own targets: what the host left in
// its state (rasterizer discard, blending, stencil, scissor, masks, ...)
// must not reach them. Bakes on both paths, their mips on the CPU and on the
// GPU, are texel for texel the same under the sentinel state as under GL's
// defaults.
TEST_P(HostGlState, BakesDrawTheSameUnderTheHostsState) {
    ASSERT_TRUE(make_context());
    // Two squares in front of the capture point, the second behind and
    // beside the first, each its own colour: faces with depth to test.
    const lc_mesh square = make_square();
    std::vector<lc_bake_item> items(2);
    const float colours[2][3] = {{0.9f, 0.2f, 0.1f}, {0.1f, 0.7f, 0.3f}};
    for (size_t i = 0; i < items.size(); ++i) {
        items[i].mesh = square;
        std::copy_n(colours[i], 3, items[i].material.base_color);
    }
    items[1].model[0] = items[1].model[5] = items[1].model[10] = items[1].model[15] = 1.0f;
    items[1].model[12] = 0.6f, items[1].model[13] = 0.5f, items[1].model[14] = -1.0f;
    const float capture[3] = {0.3f, 0.2f, 2.0f};
    lc_bake_desc bake{};
    std::copy_n(capture, 3, bake.position);
    bake.size = 16;
    bake.mips = LC_MIPS_FILTERED;
    bake.items = items.data();
    bake.item_count = uint32_t(items.size());
    auto baked = [&](uint32_t flags) {
        bake.flags = flags;
        lc_cubemap cubemap{0};
        EXPECT_EQ(lc_cubemap_bake(ctx_, &bake, &cubemap), LC_OK) << log_.errors();
        std::vector<uint8_t> texels;
        const lc::detail::Cubemap* c = ctx_->cubemaps.get(cubemap.id);
        for (int face = 0; c && face < 6; ++face)
            for (uint32_t level = 0; level < c->mip_levels; ++level)
                texels.insert(texels.end(), c->faces[face][level].begin(), c->faces[face][level].end());
        return texels;
    };
    const uint32_t kPaths[] = {0, LC_BAKE_ON_GPU | LC_BAKE_KEEP_CPU_COPY};
    std::vector<std::vector<uint8_t>> by_default;
    for (uint32_t flags : kPaths) by_default.push_back(baked(flags));
    size_t opaque = 0;  // the squares are in the faces: texels of alpha 1
    for (size_t i = 3; i < by_default[0].size(); i += 4) opaque += by_default[0][i] == 255;
    ASSERT_GT(opaque, 16u * 16 / 4) << "the squares should fill a good part of a face";
    make_host_objects();
    set_sentinel_state();
    for (size_t path = 0; path < std::size(kPaths); ++path) {
        ASSERT_EQ(by_default[path].size(), 6u * 4 * (16 * 16 + 8 * 8 + 4 * 4 + 2 * 2 + 1));
        EXPECT_TRUE(baked(kPaths[path]) == by_default[path]) << "flags 0x" << std::hex << kPaths[path];
    }
}

// Control: with the opt-out flag the same calls do change the state, so the
// comparison above can see a change.
TEST_P(HostGlState, SkipRestoreFlagLeavesTheModulesState) {
    ASSERT_TRUE(make_context(LC_CONTEXT_SKIP_STATE_RESTORE));
    make_host_objects();
    call_every_gl_entry_point();
    EXPECT_TRUE(changed("lc_draw (base colour)", "GL_CURRENT_PROGRAM")) << "lc_draw's program stays bound";
    EXPECT_TRUE(changed("lc_draw (lit, both shadows, every unit)", "unit 3 GL_TEXTURE_BINDING_2D"));
    EXPECT_TRUE(changed("lc_light_render_shadow_map (two casters)", "GL_DRAW_FRAMEBUFFER_BINDING"));
    EXPECT_TRUE(changed("build_filtered_mips_on_gpu (under its caller's guard)", "GL_CURRENT_PROGRAM"));
    EXPECT_TRUE(changed(kDeferredFirstStep, "GL_DRAW_FRAMEBUFFER_BINDING")) << "its face target stays bound";
}

// The three leaks a new user found (issue 12): each one on its own, with
// only the module's own work in the call (no host callback).
class HostGlLeaks : public HostGlState {
protected:
    void SetUp() override {
        HostGlState::SetUp();
        if (IsSkipped() || HasFailure()) return;
        ASSERT_TRUE(make_context());
        make_host_objects();
        mesh_ = make_square();
    }
    void TearDown() override {
        if (ctx_) lc_mesh_destroy(ctx_, mesh_);
        HostGlState::TearDown();
    }
    void bake() {
        lc_bake_item item{};
        item.mesh = mesh_;
        lc_bake_desc desc{};
        desc.size = 16;
        desc.items = &item;
        desc.item_count = 1;
        lc_cubemap baked{0};
        kept("lc_cubemap_bake", [&] { ASSERT_EQ(lc_cubemap_bake(ctx_, &desc, &baked), LC_OK) << log_.errors(); });
        EXPECT_EQ(lc_cubemap_destroy(ctx_, baked), LC_OK);
    }
    lc_mesh mesh_{0};
};

TEST_P(HostGlLeaks, CubemapBakeKeepsTheClearColour) {
    bake();
    EXPECT_FALSE(changed("lc_cubemap_bake", "GL_COLOR_CLEAR_VALUE")) << joined(changes_);
}

TEST_P(HostGlLeaks, CubemapBakeKeepsTheRenderbufferBinding) {
    bake();
    EXPECT_FALSE(changed("lc_cubemap_bake", "GL_RENDERBUFFER_BINDING")) << joined(changes_);
}

TEST_P(HostGlLeaks, ShadowMapRenderKeepsTheClearDepth) {
    lc_light_desc desc{};
    desc.position[2] = 10.0f;
    desc.shadow_map_size = 32;
    lc_light light{0};
    ASSERT_EQ(lc_light_create(ctx_, &desc, &light), LC_OK) << log_.errors();
    lc_shadow_caster caster{};
    caster.mesh = mesh_;
    kept("lc_light_render_shadow_map",
         [&] { ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK) << log_.errors(); });
    EXPECT_FALSE(changed("lc_light_render_shadow_map", "GL_DEPTH_CLEAR_VALUE")) << joined(changes_);
    EXPECT_EQ(lc_light_destroy(ctx_, light), LC_OK);
}

// A host program deleted while current stays a program until it is no
// longer current (GLES 3.0 §2.12.3). A module call binds its own, so the
// host's is deleted then and there; restoring it by name would be
// GL_INVALID_VALUE (Dear ImGui issue 6220). The module checks glIsProgram:
// the program is gone, so 0 is current after the call, with no error.
TEST_P(HostGlLeaks, AHostProgramPendingDeletionLeavesNoErrorBehind) {
    const HostGl& gl = host_;
    lc_draw_desc draw{};
    draw.mesh = mesh_;
    draw.view_projection[0] = draw.view_projection[5] = draw.view_projection[10] = draw.view_projection[15] = 1.0f;
    const GLuint doomed = compile_and_link(gl);
    ASSERT_NE(doomed, 0u);
    gl.UseProgram(doomed);
    gl.DeleteProgram(doomed);
    ASSERT_TRUE(gl.IsProgram(doomed)) << "still a program while current";
    ASSERT_EQ(gl.GetError(), GLenum(GL_NO_ERROR));

    ASSERT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
    EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR)) << "the restore used a name that is no longer a program";
    EXPECT_FALSE(gl.IsProgram(doomed)) << "deleted once the module's program was bound";
    EXPECT_EQ(gl.integer(GL_CURRENT_PROGRAM), 0);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();

    // Control: a live host program is restored by the same call.
    gl.UseProgram(program_);
    ASSERT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
    EXPECT_EQ(GLuint(gl.integer(GL_CURRENT_PROGRAM)), program_);
}

// A GL error the host left pending before a call is not the module's: the
// call succeeds and either leaves the error pending for the host or reports
// it once as the host's. Tried with and without LC_CONTEXT_CHECK_GL_ERRORS,
// on every kind of call that reads GL errors.
TEST_P(HostGlLeaks, AHostErrorPendingBeforeACallIsNotTheModules) {
    const HostGl& gl = host_;
    lc_light_desc light_desc{};
    light_desc.position[2] = 10.0f;
    light_desc.shadow_map_size = 32;
    const std::vector<uint8_t> texels(4 * 4 * 4, 9);
    for (uint32_t flags : {uint32_t(LC_CONTEXT_CHECK_GL_ERRORS), 0u}) {
        LogCapture log;
        lc_context_desc desc{};
        desc.get_proc_address = lc_platform_get_proc_address;
        desc.loader_user = platform_;
        desc.log = LogCapture::callback;
        desc.log_user = &log;
        desc.flags = flags;
        lc_context* ctx = nullptr;
        ASSERT_EQ(lc_context_create(&desc, &ctx), LC_OK) << log.errors();
        const std::string context = flags ? "with LC_CONTEXT_CHECK_GL_ERRORS: " : "without error checks: ";
        lc_mesh mesh{0};
        lc_light light{0};
        lc_texture texture{0};
        lc_cubemap cubemap{0}, baked{0};
        // Each call with GL_INVALID_ENUM pending before it.
        auto check = [&](const std::string& name, auto&& call) {
            log.clear();
            gl.Enable(0x1234);  // not a capability: GL_INVALID_ENUM
            const lc_result result = call();
            const GLenum after = gl.GetError();
            EXPECT_EQ(gl.GetError(), GLenum(GL_NO_ERROR)) << context << name << ": more than one error pending";
            EXPECT_EQ(result, LC_OK) << context << name << " was blamed for the host's error: " << log.errors();
            int lines = 0;
            bool says_host = false;
            for (const auto& [level, text] : log.lines) {
                if (level == LC_LOG_INFO) continue;
                ++lines;
                says_host |= text.find("host") != std::string::npos && text.find("0x0500") != std::string::npos;
            }
            const bool left_pending = after == GL_INVALID_ENUM && lines == 0;
            const bool reported_once = after == GL_NO_ERROR && lines == 1 && says_host;
            EXPECT_TRUE(left_pending || reported_once)
                << context << name << ": the error is " << (after == GL_INVALID_ENUM ? "still pending" : "gone")
                << ", and the log has " << lines << " lines:\n"
                << log.errors();
        };
        check("lc_mesh_create", [&] {
            std::swap(ctx_, ctx);
            mesh = make_square();
            std::swap(ctx_, ctx);
            return mesh.id ? LC_OK : LC_ERROR_GL;
        });
        check("lc_texture_create", [&] {
            lc_texture_desc d{};
            d.image = lc_image{4, 4, texels.data()};
            return lc_texture_create(ctx, &d, &texture);
        });
        check("lc_cubemap_create", [&] {
            lc_cubemap_desc d{};
            for (auto& face : d.faces) face = lc_image{4, 4, texels.data()};
            return lc_cubemap_create(ctx, &d, &cubemap);
        });
        check("lc_light_create", [&] { return lc_light_create(ctx, &light_desc, &light); });
        lc_shadow_caster caster{};
        caster.mesh = mesh;
        check("lc_light_render_shadow_map", [&] { return lc_light_render_shadow_map(ctx, light, &caster, 1); });
        check("lc_draw", [&] {
            lc_draw_desc d{};
            d.mesh = mesh;
            d.view_projection[0] = d.view_projection[5] = d.view_projection[10] = d.view_projection[15] = 1.0f;
            d.light = light;
            return lc_draw(ctx, &d);
        });
        lc_bake_item item{};
        item.mesh = mesh;
        auto bake = [&](uint32_t flags, lc_cubemap* out) {
            lc_bake_desc d{};
            d.size = 8;
            d.items = &item;
            d.item_count = 1;
            d.flags = flags;
            return lc_cubemap_bake(ctx, &d, out);
        };
        check("lc_cubemap_bake", [&] { return bake(0, &baked); });
        // A deferred bake draws nothing itself; its first step makes the
        // texture and draws a face, taking the host's errors first.
        lc_cubemap deferred{0};
        check("lc_cubemap_bake (LC_BAKE_DEFERRED)", [&] { return bake(LC_BAKE_ON_GPU | LC_BAKE_DEFERRED, &deferred); });
        check("lc_cubemap_update_step (a deferred bake's first)", [&] {
            const lc_update_budget one_face{1, 0};
            int complete = 0;
            return lc_cubemap_update_step(ctx, deferred, &one_face, &complete);
        });
        check("lc_context_restored", [&] {
            lc_context_lost(ctx);
            return lc_context_restored(ctx);
        });
        lc_context_destroy(ctx);
    }
}

// lc_begin / lc_end: inside the pass draws leave the module's state (that is
// the saving), every other call still restores its own, and lc_end brings
// back everything lc_begin saved.
TEST_P(HostGlLeaks, APassSavesOnceAndRestoresAtItsEnd) {
    const HostGl& gl = host_;
    lc_draw_desc draw{};
    draw.mesh = mesh_;
    draw.view_projection[0] = draw.view_projection[5] = draw.view_projection[10] = draw.view_projection[15] = 1.0f;
    lc_light_desc light_desc{};
    light_desc.position[2] = 10.0f;
    light_desc.shadow_map_size = 32;
    lc_light light{0};
    ASSERT_EQ(lc_light_create(ctx_, &light_desc, &light), LC_OK) << log_.errors();
    lc_shadow_caster caster{};
    caster.mesh = mesh_;
    GLint program_in_pass = 0, framebuffer_after_shadow = 0, viewport_after_shadow[4] = {};
    kept("the pass", [&] {
        ASSERT_EQ(lc_begin(ctx_), LC_OK) << log_.errors();
        ASSERT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
        program_in_pass = gl.integer(GL_CURRENT_PROGRAM);
        ASSERT_EQ(lc_light_render_shadow_map(ctx_, light, &caster, 1), LC_OK) << log_.errors();
        framebuffer_after_shadow = gl.integer(GL_DRAW_FRAMEBUFFER_BINDING);
        gl.GetIntegerv(GL_VIEWPORT, viewport_after_shadow);
        draw.light = light;
        ASSERT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
        ASSERT_EQ(lc_end(ctx_), LC_OK) << log_.errors();
    });
    EXPECT_TRUE(changes_.empty()) << joined(changes_);
    EXPECT_NE(GLuint(program_in_pass), program_) << "a draw in a pass restores nothing: the module's program is bound";
    EXPECT_EQ(GLuint(framebuffer_after_shadow), framebuffers_[0]) << "the shadow map restores the host's framebuffer";
    EXPECT_EQ(viewport_after_shadow[2], 40) << "... and viewport, for the draws after it";
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
    EXPECT_EQ(lc_light_destroy(ctx_, light), LC_OK);
}

TEST_P(HostGlLeaks, PassMisuseIsOneErrorLine) {
    expect_rejected(lc_end(ctx_), LC_ERROR_INVALID_ARGUMENT, {"lc_end", "no pass"});
    EXPECT_EQ(lc_begin(nullptr), LC_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(lc_end(nullptr), LC_ERROR_INVALID_ARGUMENT);
    // A nested lc_begin is refused and the open pass keeps what it saved.
    kept("a pass with a nested lc_begin", [&] {
        ASSERT_EQ(lc_begin(ctx_), LC_OK);
        host_.UseProgram(0);  // the host's own GL inside the pass: not what lc_begin saved
        expect_rejected(lc_begin(ctx_), LC_ERROR_INVALID_ARGUMENT, {"lc_begin", "already open"});
        ASSERT_EQ(lc_end(ctx_), LC_OK);
    });
    EXPECT_TRUE(changes_.empty()) << joined(changes_);
    // Destroying a context inside its pass: one line, and the state back.
    lc_context* second = nullptr;
    lc_context_desc desc{};
    desc.get_proc_address = lc_platform_get_proc_address;
    desc.loader_user = platform_;
    desc.log = LogCapture::callback;
    desc.log_user = &log_;
    ASSERT_EQ(lc_context_create(&desc, &second), LC_OK);
    log_.clear();
    kept("lc_context_destroy inside a pass", [&] {
        ASSERT_EQ(lc_begin(second), LC_OK);
        std::swap(ctx_, second);
        const lc_mesh mesh = make_square();
        lc_draw_desc draw{};
        draw.mesh = mesh;
        draw.view_projection[0] = draw.view_projection[5] = draw.view_projection[10] = draw.view_projection[15] = 1;
        EXPECT_EQ(lc_draw(ctx_, &draw), LC_OK) << log_.errors();
        std::swap(ctx_, second);
        lc_context_destroy(second);
    });
    EXPECT_TRUE(changes_.empty()) << joined(changes_);
    expect_rejected(LC_OK, LC_OK, {"lc_context_destroy", "pass is still open"});
    // A loss inside a pass: lc_begin is refused while lost, lc_end closes
    // the pass without a GL call, and a new pass works after the restore.
    ASSERT_EQ(lc_begin(ctx_), LC_OK);
    ASSERT_EQ(lc_context_lost(ctx_), LC_OK);
    expect_rejected(lc_begin(ctx_), LC_ERROR_CONTEXT_LOST, {"lc_begin", "lost"});
    EXPECT_EQ(lc_end(ctx_), LC_OK) << log_.errors();
    ASSERT_EQ(lc_context_restored(ctx_), LC_OK) << log_.errors();
    EXPECT_EQ(lc_begin(ctx_), LC_OK);
    EXPECT_EQ(lc_end(ctx_), LC_OK);
    EXPECT_EQ(log_.count(LC_LOG_ERROR), 0) << log_.errors();
}

LC_INSTANTIATE_GL_TEST(HostGlState);
LC_INSTANTIATE_GL_TEST(HostGlLeaks);

}  // namespace
}  // namespace lc_test
