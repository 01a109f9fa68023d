/*
 * localcube.h — locally corrected cubemap effects for OpenGL ES 3.0 hosts.
 *
 * The one public header of the localcube module. C99; callers need no GL
 * header (GL object names are plain uint32_t).
 *
 * ---------------------------------------------------------------------------
 * Conventions
 * ---------------------------------------------------------------------------
 * - Prefix: functions and types `lc_`, enums and macros `LC_`.
 * - Context: an opaque lc_context* made by lc_context_create(). It draws on
 *   the host's current GL ES 3.0 context (or a desktop core profile >= 3.3
 *   with GL_ARB_ES3_compatibility). No global state: contexts are
 *   independent. A context is used from one thread at a time, the thread on
 *   which its GL context is current.
 * - Handles: resources are small structs holding a 32-bit id (slot index and
 *   generation counter); id 0 is never valid. A destroyed (stale) handle, or
 *   one from another context or of another type, is detected and answered
 *   with LC_ERROR_INVALID_HANDLE; it is never dereferenced. Destroying the
 *   zero handle ({0}) does nothing and returns LC_OK, like free(NULL), so a
 *   host can clean up a half-made scene without checks. (Generations start
 *   at a per-context, per-type offset, so a foreign handle is detected unless
 *   its 16-bit generation happens to match: 1 in 65536.)
 * - Desc structs: every lc_*_desc may be zero-initialized; the comment on each
 *   field says what zero means. New fields are only ever added where zero
 *   keeps the earlier behaviour.
 * - Enums: each has a *_FORCE_32BIT member so that any 32-bit value a host
 *   passes is a valid value of the type; unknown values are rejected with
 *   LC_ERROR_INVALID_ARGUMENT, never undefined behaviour.
 * - Errors: every call that can fail returns an lc_result. Bad input gets a
 *   specific code, one log line through the host's logger (none: silent), and
 *   leaves every existing object untouched. Nothing aborts or throws across
 *   this boundary.
 * - Memory: the module keeps a CPU copy of every mesh, texture and cubemap
 *   it was given, so lc_context_restored() can rebuild them after a context
 *   loss (a cubemap may be made without one: LC_CUBEMAP_NO_CPU_COPY). Every
 *   CPU allocation it makes goes through the host's lc_allocation_callbacks
 *   (see there), and running out is LC_ERROR_OUT_OF_MEMORY with one log
 *   line, never an abort.
 *
 * ---------------------------------------------------------------------------
 * The host's GL state
 * ---------------------------------------------------------------------------
 * Every call that touches GL saves the state it changes and restores it
 * before returning, unless the context was created with
 * LC_CONTEXT_SKIP_STATE_RESTORE (for hosts that set their own state before
 * each draw anyway; glGet* can be slow on some drivers), or the call is an
 * lc_draw between lc_begin() and lc_end() (one save and restore for the
 * whole pass). The state a call may change, and hence restores, is drawn
 * from this list, by group; nothing outside it is changed:
 *   - program: GL_CURRENT_PROGRAM. A host program deleted while current
 *     (glDeleteProgram on the bound program) is deleted for good once the
 *     module binds its own; the module then leaves 0 current rather than
 *     bind a name that is no longer a program
 *   - vertex array: GL_VERTEX_ARRAY_BINDING and the GL_ARRAY_BUFFER binding
 *     (element-array bindings belong to the VAO; the host's VAOs are never
 *     modified)
 *   - textures: GL_ACTIVE_TEXTURE and, on units 0..LC_MAX_TEXTURE_UNITS-1,
 *     the GL_TEXTURE_2D and GL_TEXTURE_CUBE_MAP bindings and the sampler
 *     binding (no other unit or texture target is touched)
 *   - framebuffer: draw and read framebuffer bindings (glDrawBuffers and
 *     glReadBuffer are only ever called on the module's own framebuffers)
 *   - viewport
 *   - raster: GL_DEPTH_TEST enable, depth func, depth write mask; GL_BLEND
 *     enable; GL_CULL_FACE enable, cull face mode, front face;
 *     GL_POLYGON_OFFSET_FILL enable, factor and units; GL_STENCIL_TEST,
 *     GL_SCISSOR_TEST and GL_RASTERIZER_DISCARD enables (the last only in
 *     the module's own passes: bakes, their mips, shadow maps, which must
 *     draw whatever the host left on); colour write mask;
 *     GL_TEXTURE_CUBE_MAP_SEAMLESS enable (desktop GL only; always on in ES)
 *   - pixel store: GL_PACK_ALIGNMENT, _ROW_LENGTH, _SKIP_ROWS, _SKIP_PIXELS,
 *     GL_UNPACK_ALIGNMENT, _ROW_LENGTH, _SKIP_ROWS, _SKIP_PIXELS,
 *     _IMAGE_HEIGHT, _SKIP_IMAGES, and the GL_PIXEL_PACK_BUFFER and
 *     GL_PIXEL_UNPACK_BUFFER bindings
 *   - clear values: clear colour, clear depth, clear stencil
 *   - renderbuffer: GL_RENDERBUFFER_BINDING
 *   - uniform buffers: the generic GL_UNIFORM_BUFFER binding and the indexed
 *     bindings (buffer, offset, size) of binding points 0..7, where the
 *     module's uniform blocks go; points 8 and up are never touched
 * Blend function, equation and colour, stencil functions, operations and
 * masks, depth range, scissor box, dither, sample coverage, primitive
 * restart, line width, hints, generic vertex attribute
 * values and the copy, transform feedback and other buffer bindings are
 * never changed (tests/gl/gl_state_test.cpp checks all of these, and the
 * list above, around every call).
 * Each function's comment says which of these groups it touches.
 *
 * GL errors the host left pending when a call starts are the host's. GL
 * cannot put an error back once read, so a call that reads errors itself
 * (debug builds, LC_CONTEXT_CHECK_GL_ERRORS, and the creating calls, which
 * watch for GL_OUT_OF_MEMORY) first reads them and logs one warning naming
 * them as the host's ("lc_draw: GL error 0x0500 was left pending by the host
 * before the call; not localcube's"); they never fail the call. A call that
 * reads no errors leaves them pending for the host's own glGetError.
 *
 * Frame captures: where the context has KHR_debug (core in ES 3.2 and
 * desktop 4.3, or the extension), the module's GL objects carry labels,
 * "localcube cubemap 'room'", "localcube program 'env+box'" and so on, and
 * each call's GL work is a debug group "localcube lc_draw" (balanced, and
 * none pushed when the host's group stack is full; lc_begin/lc_end open no
 * group of their own, since the host's may interleave with the pass).
 *
 * ---------------------------------------------------------------------------
 * Context loss (Android)
 * ---------------------------------------------------------------------------
 * When the EGL context is lost, call lc_context_lost(): the module forgets
 * its GL names without deleting them. Once a new context is current, call
 * lc_context_restored(): GL objects are recreated from the CPU copies
 * (lights' shadow maps come back empty until the next render).
 * Handles stay valid throughout; nothing the host registered is lost. Drawing
 * while lost returns LC_ERROR_CONTEXT_LOST.
 *
 * ---------------------------------------------------------------------------
 * Versioning and compatibility
 * ---------------------------------------------------------------------------
 * - LC_API_VERSION is major.minor.patch (LC_MAKE_VERSION); lc_api_version()
 *   returns the one the library was built with, so a host can refuse a
 *   mismatched header at run time.
 * - The promise is source compatibility: a program that zero-initialises its
 *   desc structs (`lc_mesh_desc d = {0};`) and sets the fields it knows keeps
 *   compiling and behaving the same across minor versions, because fields
 *   are only ever added where zero keeps the old behaviour. Binary layout is
 *   not promised across minor versions while the major version is 0.
 * - The shared library's SOVERSION is "0.<minor>" and changes with every 0.x
 *   minor version, so a host linked against one minor never loads another by
 *   accident. Patch versions change no API.
 * - CHANGELOG.md lists what each version added or changed.
 */
#ifndef LOCALCUBE_H
#define LOCALCUBE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(LC_BUILDING_MODULE) && defined(__GNUC__)
#define LC_API __attribute__((visibility("default")))
#else
#define LC_API
#endif

/* ------------------------------------------------------------------------ */
/* Version                                                                  */
/* ------------------------------------------------------------------------ */

#define LC_MAKE_VERSION(major, minor, patch) (((major) << 22) | ((minor) << 12) | (patch))
/* The API this header describes. Compare with lc_api_version() at run time
 * to detect a header/library mismatch. */
#define LC_API_VERSION LC_MAKE_VERSION(0, 4, 0)

/* The LC_API_VERSION the library was built with. */
LC_API uint32_t lc_api_version(void);

/* ------------------------------------------------------------------------ */
/* Results and logging                                                      */
/* ------------------------------------------------------------------------ */

typedef enum lc_result {
    LC_OK = 0,
    LC_ERROR_INVALID_ARGUMENT, /* null pointer, NaN or inf, zero or absurd size, bad enum */
    LC_ERROR_INVALID_HANDLE,   /* id 0, destroyed, or from another context */
    LC_ERROR_OUT_OF_MEMORY,    /* CPU allocation or GL_OUT_OF_MEMORY */
    LC_ERROR_LIMIT_REACHED,    /* a resource pool is full (65535 objects of one type) */
    LC_ERROR_UNSUPPORTED,      /* the GL context lacks a required version, entry point or format */
    LC_ERROR_SHADER,           /* a shader variant failed to compile or link (info log is logged) */
    LC_ERROR_GL,               /* an unexpected GL error */
    LC_ERROR_CONTEXT_LOST,     /* called between lc_context_lost() and lc_context_restored() */
    LC_ERROR_IO,               /* a file could not be opened, read or decoded (the log names it) */
    LC_RESULT_COUNT,
    LC_RESULT_FORCE_32BIT = 0x7FFFFFFF
} lc_result;

/* A static, human-readable name for a result, e.g. "LC_ERROR_INVALID_HANDLE". */
LC_API const char* lc_result_string(lc_result result);

typedef enum lc_log_level {
    LC_LOG_ERROR = 0, /* a call failed; the line says which call and why */
    LC_LOG_WARNING,   /* a call succeeded but something was adjusted or ignored */
    LC_LOG_INFO,      /* one-off facts: GL version, programs built */
    LC_LOG_FORCE_32BIT = 0x7FFFFFFF
} lc_log_level;

/* The host's logger. `message` is one line without a trailing newline, valid
 * only during the call. */
typedef void (*lc_log_fn)(lc_log_level level, const char* message, void* user);

/* ------------------------------------------------------------------------ */
/* Context                                                                  */
/* ------------------------------------------------------------------------ */

/* A GL entry point as the loader returns it; cast by the module. */
typedef void (*lc_gl_proc)(void);

/* Looks up a GL entry point by name ("glDrawElements"); returns NULL if
 * missing. eglGetProcAddress, OSMesaGetProcAddress or SDL_GL_GetProcAddress
 * wrapped to take `user` are all fine. */
typedef lc_gl_proc (*lc_get_proc_address_fn)(void* user, const char* name);

typedef enum lc_context_flags {
    /* Do not save and restore GL state around calls (see "The host's GL
     * state" above). The host promises to set all the state it relies on
     * after every localcube call. */
    LC_CONTEXT_SKIP_STATE_RESTORE = 1u << 0,
    /* Call glGetError after each GL-touching call and log any error even in
     * release builds (debug builds always check). */
    LC_CONTEXT_CHECK_GL_ERRORS = 1u << 1,
    LC_CONTEXT_FLAGS_FORCE_32BIT = 0x7FFFFFFF
} lc_context_flags;

/* The host's allocator, in the pattern of Vulkan's VkAllocationCallbacks
 * (and VMA's) and sokol's sg_allocator. `alloc_fn` returns a block of
 * `size` bytes (never 0) aligned to `alignment` (a power of two, at most
 * alignof(max_align_t)), or NULL when there is no memory: the call that
 * asked then fails with LC_ERROR_OUT_OF_MEMORY and one log line naming it
 * and the size, and every object made before stays as it was. `free_fn`
 * takes a block `alloc_fn` returned, never NULL. There is no realloc: where a
 * decoder grows a buffer (stb_image), the module allocates the new size,
 * copies and frees the old. Both are called on the context's thread, from
 * inside lc_* calls only; the module's blocks are all freed by
 * lc_context_destroy (by then alloc_fn and free_fn calls balance).
 *
 * What goes through them: every CPU allocation the module makes. The
 * context's own block, its handle tables, every object's struct and label,
 * the program cache with its tables and shader sources, lc_prepare's
 * lists, the CPU copies of cubemaps (every face and mip level), textures
 * and meshes, mip filtering's scratch and tables, decoded and encoded
 * images (stb_image's and stb_image_write's own blocks included), files
 * read whole, KTX parsing, ASTC blocks, the program-binary blob and bake
 * read-backs. Log lines and failure texts are formatted in fixed buffers
 * on the stack. Outside them: the GL driver's memory, the C library's own
 * (a FILE's buffer), and astcenc's while lc_cubemap_save_ktx encodes ASTC:
 * astcenc makes its context with operator new, so its running out is not
 * the module's to report. (tests/check_allocations.cmake fails the tests
 * if an object of the module calls operator new or malloc.) */
typedef void* (*lc_alloc_fn)(size_t size, size_t alignment, void* user_data);
typedef void (*lc_free_fn)(void* pointer, void* user_data);

/* (The members are not called alloc and free, which a host's debug
 * allocator may #define.) */
typedef struct lc_allocation_callbacks {
    lc_alloc_fn alloc_fn; /* 0 (with free_fn 0) = malloc */
    lc_free_fn free_fn;   /* 0 (with alloc_fn 0) = free; one without the other is an error */
    void* user_data;      /* passed to both */
} lc_allocation_callbacks;

typedef struct lc_context_desc {
    lc_get_proc_address_fn get_proc_address; /* required */
    void* loader_user;                       /* passed to get_proc_address; 0 = NULL */
    lc_log_fn log;                           /* 0 = no logging */
    void* log_user;                          /* passed to log */
    uint32_t flags;                          /* lc_context_flags; 0 = save/restore state */
    lc_allocation_callbacks allocator;       /* (0.4.0) all CPU memory; zero = malloc and free */
} lc_context_desc;

typedef struct lc_context lc_context;

/* Creates a context on the GL context current on this thread: loads the GL
 * entry points and checks the GL version. The context's own memory comes
 * from desc.allocator. On failure `*out` is NULL.
 * Errors: LC_ERROR_INVALID_ARGUMENT (desc or out NULL, no loader, one of
 * allocator.alloc_fn and allocator.free_fn without the other),
 * LC_ERROR_UNSUPPORTED (GL too old or an entry point missing; logged by name),
 * LC_ERROR_OUT_OF_MEMORY. GL state touched: none. */
LC_API lc_result lc_context_create(const lc_context_desc* desc, lc_context** out);

/* Deletes every GL object the context made and frees it. Its GL context must
 * be current (or lost: then no GL call is made). NULL is ignored. Inside an
 * lc_begin() pass (a misuse: one error line) it first restores the host's
 * state as lc_end() would. */
LC_API void lc_context_destroy(lc_context* ctx);

/* The GL context was lost: forget every GL name without deleting it. No GL
 * call is made. Handles stay valid. Calling it twice is harmless. Inside an
 * lc_begin() pass the pass stays open, but the state it saved is dropped
 * (it belonged to the lost context): lc_end() then restores nothing, and
 * draws until then restore their own state again. */
LC_API lc_result lc_context_lost(lc_context* ctx);

/* A new GL context is current: reload entry points and recreate every mesh,
 * cubemap and texture from its CPU copy (imported cubemaps wait for
 * lc_cubemap_set_import). Programs are rebuilt on the next draw.
 * Errors: as lc_context_create; on failure the context stays lost and may be
 * restored again. GL state touched: vertex array, textures (unit 0),
 * framebuffer, pixel store. */
LC_API lc_result lc_context_restored(lc_context* ctx);

/* Replaces the loader used from now on, e.g. before lc_context_restored()
 * when the new GL context has its own (a new OSMesa or platform instance).
 * Loads nothing itself. Errors: LC_ERROR_INVALID_ARGUMENT (get_proc_address
 * NULL; the old loader stays). */
LC_API lc_result lc_context_set_loader(lc_context* ctx, lc_get_proc_address_fn get_proc_address, void* loader_user);

/* ------------------------------------------------------------------------ */
/* Meshes                                                                   */
/* ------------------------------------------------------------------------ */

typedef struct lc_mesh {
    uint32_t id;
} lc_mesh;

/* The type of a mesh's or host geometry's indices (lc_mesh_desc.index_data,
 * lc_host_geometry), drawn with glDrawElements of that GL type. */
typedef enum lc_index_type {
    LC_INDEX_NONE = 0, /* zero: no indices (glDrawArrays) */
    LC_INDEX_UINT16,   /* uint16_t, GL_UNSIGNED_SHORT */
    LC_INDEX_UINT32,   /* uint32_t, GL_UNSIGNED_INT */
    LC_INDEX_UINT8,    /* uint8_t, GL_UNSIGNED_BYTE (since 0.4.0) */
    LC_INDEX_FORCE_32BIT = 0x7FFFFFFF
} lc_index_type;

/* Where one attribute's value for each vertex lies in the array the mesh
 * desc points at, in bytes. Values are floats, read byte by byte: no
 * alignment is asked of the array. Vertex i's value starts at
 * offset + i * stride, so the array holds at least
 * offset + (vertex_count - 1) * stride + the value's size bytes. */
typedef struct lc_attribute_layout {
    uint32_t stride; /* from one vertex's value to the next: at least the value's size (12 bytes for
                        a position or normal, 8 for a texcoord), at most LC_MAX_VERTEX_STRIDE;
                        0 = the value's size (tightly packed) */
    uint32_t offset; /* from the pointer to vertex 0's value: its place within one vertex, so
                        offset + the value's size <= the stride (after its default); 0 = at the pointer */
} lc_attribute_layout;

/* The largest lc_attribute_layout.stride, in bytes. */
#define LC_MAX_VERTEX_STRIDE 2048u

/* How lc_mesh_desc's vertex arrays are laid out; all zero = each array
 * tightly packed, as before 0.4.0. An interleaved buffer (position, normal,
 * texcoord per vertex, 32 bytes) is described by pointing positions, normals
 * and texcoords at the buffer's start with strides of 32 and offsets 0, 12
 * and 24 (or at each attribute's first value, with offsets 0). */
typedef struct lc_vertex_layout {
    lc_attribute_layout position;
    lc_attribute_layout normal;
    lc_attribute_layout texcoord; /* with texcoords */
} lc_vertex_layout;

/* Triangle list geometry. Arrays are copied; the caller may free them after
 * the call. Attributes are floats, tightly packed unless `layout` says
 * otherwise. Indices are either uint32 in `indices` (the form before 0.4.0)
 * or 8, 16 or 32-bit in `index_data`, never both; the mesh keeps and uploads
 * them at the width given (GL_UNSIGNED_BYTE, _SHORT or _INT), widening
 * nothing. Fields after `label` are new in 0.4.0; zero keeps the earlier
 * meaning. */
typedef struct lc_mesh_desc {
    const float* positions;   /* required: 3 floats per vertex, object space */
    const float* normals;     /* required: 3 floats per vertex, finite, need not be unit length; one
                               shorter than 1e-6 (zero, say) is repaired: see lc_mesh_create */
    const float* texcoords;   /* 2 floats per vertex; 0 = none */
    uint32_t vertex_count;    /* required, > 0 */
    const uint32_t* indices;  /* uint32 indices; 0 = none (then index_data, or non-indexed:
                               vertices taken three at a time) */
    uint32_t index_count;     /* with indices or index_data: > 0 and a multiple of 3; each index
                               < vertex_count */
    const char* label;        /* name used in log lines; 0 = "mesh" */
    lc_vertex_layout layout;  /* strides and offsets of the three arrays; zero = tightly packed */
    const void* index_data;   /* index_count indices of index_type; 0 = none (then `indices`) */
    lc_index_type index_type; /* with index_data: LC_INDEX_UINT8, _UINT16 or _UINT32 (required);
                                 without it: 0 */
} lc_mesh_desc;

/* Uploads a mesh. Validation: positions and normals finite, counts,
 * indices and layout as above. Normals shorter than 1e-6 (zero-length ones,
 * as some assets hold on a face) would normalise to NaN: each is replaced by
 * the unit sum of the geometric normals of the triangles that use the
 * vertex (weighted by area, counter-clockwise front), or, where those cancel,
 * by the first such triangle's, and one warning names how many there were
 * and the first vertex index; a vertex no triangle of non-zero area uses
 * (never drawn) gets +z. Repairing serves a host better than refusing the
 * whole asset for one bad face, and the warning still tells it. NaN or
 * infinite normals are rejected like NaN positions.
 * The module stores the positions relative to the centre of their bounding
 * box and keeps that centre in double, adding it back (in double, with the
 * model matrix) wherever the mesh is drawn: vertices far from the origin
 * (1e5, say) draw as well as the same mesh at the origin moved there by its
 * model matrix. Errors: LC_ERROR_INVALID_ARGUMENT, LC_ERROR_OUT_OF_MEMORY,
 * LC_ERROR_LIMIT_REACHED, LC_ERROR_CONTEXT_LOST. On failure `*out` is {0}.
 * GL state touched: vertex array binding, GL_ARRAY_BUFFER binding. */
LC_API lc_result lc_mesh_create(lc_context* ctx, const lc_mesh_desc* desc, lc_mesh* out);

/* Destroys a mesh; its handle becomes stale. Errors: LC_ERROR_INVALID_HANDLE.
 * GL state touched: none that is restorable (buffers are deleted). */
LC_API lc_result lc_mesh_destroy(lc_context* ctx, lc_mesh mesh);

/* ------------------------------------------------------------------------ */
/* Cubemaps                                                                 */
/* ------------------------------------------------------------------------ */

typedef struct lc_cubemap {
    uint32_t id;
} lc_cubemap;

/* The largest side of any image the module takes: cubemap faces, textures,
 * bakes, imports and files. */
#define LC_MAX_IMAGE_SIZE 16384u

typedef enum lc_pixel_format {
    LC_FORMAT_RGBA8 = 0, /* zero: 4 x uint8, normalized */
    LC_FORMAT_RGBA16F,   /* 4 x IEEE half float (uint16_t bit patterns) */
    LC_FORMAT_ASTC_4x4,  /* ASTC LDR, 4x4 blocks (8 bits a texel); from files only */
    LC_FORMAT_ASTC_8x8,  /* ASTC LDR, 8x8 blocks (2 bits a texel); from files only */
    LC_FORMAT_COUNT,
    LC_FORMAT_FORCE_32BIT = 0x7FFFFFFF
} lc_pixel_format;

/* Face order, as GL numbers them: +X, -X, +Y, -Y, +Z, -Z. Face images follow
 * the GL cubemap conventions (OpenGL ES 3.0 §3.8.10): rows top to bottom as
 * glTexImage2D takes them. */
typedef enum lc_cube_face {
    LC_FACE_POSITIVE_X = 0,
    LC_FACE_NEGATIVE_X,
    LC_FACE_POSITIVE_Y,
    LC_FACE_NEGATIVE_Y,
    LC_FACE_POSITIVE_Z,
    LC_FACE_NEGATIVE_Z,
    LC_FACE_COUNT,
    LC_FACE_FORCE_32BIT = 0x7FFFFFFF
} lc_cube_face;

/* One face image: tightly packed rows of `width` pixels in the cubemap's format. */
typedef struct lc_image {
    uint32_t width;
    uint32_t height;
    const void* pixels;
} lc_image;

typedef enum lc_mip_mode {
    LC_MIPS_NONE = 0, /* zero: one level, no mip chain */
    LC_MIPS_GENERATE, /* full chain: cubemaps box-filter it on the CPU (kept, saved,
                             the same on every driver); 2D textures use glGenerateMipmap */
    /* Cubemaps only: a full chain where level L is level 0 blurred by a
     * Gaussian lobe on the sphere, across face seams, whose width grows
     * with L (see LC_FILTERED_LOD_ANGLE), so a LOD means an angle:
     * roughness and shadow softness map to LOD predictably. */
    LC_MIPS_FILTERED,
    LC_MIPS_FORCE_32BIT = 0x7FFFFFFF
} lc_mip_mode;

/* With LC_MIPS_FILTERED, the standard deviation in radians of the blur lobe
 * of level L is LC_FILTERED_LOD_ANGLE * 2^L / size: about half a level-L
 * texel (a level-L texel spans about 2 / (size >> L) radians near a face
 * centre), so LOD L blurs by that angle: a softness or roughness that wants
 * a lobe of s radians reads LOD log2(s * size). Level 0 is not blurred.
 * (Measured on a 64^2 cubemap: within 11% of this at every level.) */
#define LC_FILTERED_LOD_ANGLE 1.0f

typedef enum lc_cubemap_flags {
    /* Keep no CPU copy once the cubemap is uploaded: its pixels and mip
     * chain are freed at the end of lc_cubemap_create, so it costs GPU
     * memory alone (during the call the module still holds one copy, which
     * the mips are made from). The host then owns the pixels for a context
     * loss: after lc_context_restored() the cubemap has no texture, and
     * lc_draw calls that read it (an environment, a blended probe's or a
     * light's shadow probe's cubemap) return LC_ERROR_CONTEXT_LOST with one
     * log line, until the host calls lc_cubemap_resupply() with its pixels.
     * Saving it (lc_cubemap_save_ktx, _png_faces) is LC_ERROR_UNSUPPORTED. */
    LC_CUBEMAP_NO_CPU_COPY = 1u << 0,
    LC_CUBEMAP_FLAGS_FORCE_32BIT = 0x7FFFFFFF
} lc_cubemap_flags;

typedef struct lc_cubemap_desc {
    lc_image faces[LC_FACE_COUNT]; /* required: six square faces of equal size, 1..LC_MAX_IMAGE_SIZE */
    lc_pixel_format format;        /* 0 = LC_FORMAT_RGBA8 */
    lc_mip_mode mips;              /* 0 = LC_MIPS_NONE */
    const char* label;             /* name used in log lines; 0 = "cubemap" */
    uint32_t flags;                /* (0.4.0) lc_cubemap_flags; 0 = keep a CPU copy for context loss */
} lc_cubemap_desc;

/* Uploads a cubemap from memory. Its CPU copy (and mip chain) is made, from
 * the host's allocator, before any GL call. Errors: LC_ERROR_INVALID_ARGUMENT (a missing
 * face, faces not square or of unequal size, zero or > LC_MAX_IMAGE_SIZE size, unknown
 * format or flag; the log line names the face), LC_ERROR_UNSUPPORTED,
 * LC_ERROR_OUT_OF_MEMORY (the allocator refused the copy or the mips: the
 * log line gives the size; or GL_OUT_OF_MEMORY), LC_ERROR_LIMIT_REACHED,
 * LC_ERROR_CONTEXT_LOST. On failure `*out` is {0}. GL state touched: active
 * texture, unit 0 cube-map binding, GL_UNPACK_ALIGNMENT. */
LC_API lc_result lc_cubemap_create(lc_context* ctx, const lc_cubemap_desc* desc, lc_cubemap* out);

/* Gives an LC_CUBEMAP_NO_CPU_COPY cubemap its pixels again, e.g. after
 * lc_context_restored(): `desc` is checked as lc_cubemap_create checks it
 * and must have the cubemap's face size, format and mip mode (its label and
 * flags are ignored). A new texture is made from it (mips included) and,
 * once it is, replaces the old one if there was one; on failure the
 * cubemap keeps what it had. Errors: LC_ERROR_INVALID_HANDLE,
 * LC_ERROR_INVALID_ARGUMENT (as lc_cubemap_create; a cubemap that keeps a
 * CPU copy or was imported; a size, format or mip mode not the cubemap's),
 * LC_ERROR_OUT_OF_MEMORY, LC_ERROR_CONTEXT_LOST. GL state touched: as
 * lc_cubemap_create. */
LC_API lc_result lc_cubemap_resupply(lc_context* ctx, lc_cubemap cubemap, const lc_cubemap_desc* desc);

/* Destroys a cubemap; its handle becomes stale. Errors: LC_ERROR_INVALID_HANDLE. */
LC_API lc_result lc_cubemap_destroy(lc_context* ctx, lc_cubemap cubemap);

/* The GL texture name of a cubemap (0 while the context is lost, and while
 * a LC_BAKE_DEFERRED bake is pending), for hosts
 * that sample it in their own shaders. The module still owns it.
 * Errors: LC_ERROR_INVALID_HANDLE, LC_ERROR_INVALID_ARGUMENT (out NULL). */
LC_API lc_result lc_cubemap_gl_texture(lc_context* ctx, lc_cubemap cubemap, uint32_t* out);

/* How the faces of a cubemap are laid out in files. */
typedef enum lc_cubemap_layout {
    /* Zero: six files, one face each, in lc_cube_face order. */
    LC_LAYOUT_SIX_FILES = 0,
    /* One image 4 faces wide and 3 high, each cell a face exactly as the
     * six-file layout takes it (GL orientation):
     *          [+Y]
     *     [-X] [+Z] [+X] [-Z]
     *          [-Y]                                                          */
    LC_LAYOUT_HORIZONTAL_CROSS,
    /* One image 3 faces wide and 4 high, as the horizontal cross with -Z moved
     * below -Y and turned 180 degrees (so its edges meet -Y's):
     *          [+Y]
     *     [-X] [+Z] [+X]
     *          [-Y]
     *          [-Z rotated 180]                                              */
    LC_LAYOUT_VERTICAL_CROSS,
    LC_LAYOUT_COUNT,
    LC_LAYOUT_FORCE_32BIT = 0x7FFFFFFF
} lc_cubemap_layout;

/* Each image comes from a file (its path) or from the host's memory (its
 * data and size: the bytes of a whole file, e.g. an Android asset): exactly
 * one of the two. Memory is read during lc_cubemap_load only, never kept. */
typedef struct lc_cubemap_file_desc {
    lc_cubemap_layout layout;              /* 0 = LC_LAYOUT_SIX_FILES */
    const char* face_paths[LC_FACE_COUNT]; /* six files, with LC_LAYOUT_SIX_FILES; 0 = that face from face_data */
    const char* cross_path;                /* one file, with a cross layout; 0 = from cross_data */
    lc_mip_mode mips;                      /* 0 = LC_MIPS_NONE */
    const char* label;                     /* 0 = the first path, or "cubemap" */
    /* With LC_LAYOUT_SIX_FILES: face f's file bytes, face_sizes[f] of them
     * (bytes, not 0), in lc_cube_face order; 0 = that face from face_paths[f]. */
    const void* face_data[LC_FACE_COUNT];
    size_t face_sizes[LC_FACE_COUNT]; /* bytes at face_data[f]; 0 with face_data[f] 0 */
    const void* cross_data;           /* with a cross layout: the image file's bytes; 0 = from cross_path */
    size_t cross_size;                /* bytes at cross_data; 0 with cross_data 0 */
} lc_cubemap_file_desc;

/* Loads a cubemap from PNG, JPEG or Radiance HDR images (stb_image's
 * decoders of those three; its others are not built in), each a file or a
 * file's bytes in memory (decoded the same way).
 * 8-bit images give LC_FORMAT_RGBA8; HDR ones LC_FORMAT_RGBA16F
 * (values beyond the half-float range are clamped to 65504). All six faces
 * must be images of one kind. Errors: LC_ERROR_IO (a file missing, or a file
 * or buffer not an image: the log names the file or the data field and
 * stb_image's reason), LC_ERROR_INVALID_ARGUMENT (for an image the layout
 * needs, both or neither of its path and data, a size of 0 with data or a
 * size without data: the log names the field; faces not square or of
 * unequal size, a cross whose size is not 4:3 or 3:4 of square cells, an
 * image wider or higher than the layout allows with LC_MAX_IMAGE_SIZE faces
 * (refused before it is decoded), mixed 8-bit and HDR images),
 * LC_ERROR_OUT_OF_MEMORY (the host's allocator refused a file's, a
 * decode's or a face's buffer: the log line names it and the size), then
 * as lc_cubemap_create. Nothing is created on failure. GL state touched: as
 * lc_cubemap_create. */
LC_API lc_result lc_cubemap_load(lc_context* ctx, const lc_cubemap_file_desc* desc, lc_cubemap* out);

typedef struct lc_cubemap_import_desc {
    uint32_t gl_texture; /* required: a complete GL_TEXTURE_CUBE_MAP texture of the host's */
    uint32_t size;       /* required: its level-0 face size in pixels */
    uint32_t mip_levels; /* levels the host filled; 0 = 1 */
    const char* label;   /* 0 = "imported cubemap" */
} lc_cubemap_import_desc;

/* Wraps a host's own cubemap texture. The module samples it but never
 * deletes it, changes its parameters or keeps a CPU copy: after a context
 * loss, lc_context_restored() leaves an imported cubemap without a texture
 * (draws that use it fail with LC_ERROR_CONTEXT_LOST) until the host calls
 * lc_cubemap_set_import() with the recreated texture. Errors:
 * LC_ERROR_INVALID_ARGUMENT (name 0, size 0 or > LC_MAX_IMAGE_SIZE, mip_levels beyond
 * log2(size) + 1). GL state touched: none. */
LC_API lc_result lc_cubemap_import(lc_context* ctx, const lc_cubemap_import_desc* desc, lc_cubemap* out);

/* Points an imported cubemap at a (recreated) host texture of the same
 * size. Errors: LC_ERROR_INVALID_HANDLE, LC_ERROR_INVALID_ARGUMENT (the
 * cubemap is not imported, or gl_texture is 0). */
LC_API lc_result lc_cubemap_set_import(lc_context* ctx, lc_cubemap cubemap, uint32_t gl_texture);

/* Progress of long work (bakes, filtering, compression, saving). `stage`
 * names what is being done ("bake faces", "filter", "ASTC 4x4", ...);
 * `done` of `total` units of it are finished. Called from the calling
 * thread, at least once at the end of each stage with done == total. */
typedef void (*lc_progress_fn)(const char* stage, uint32_t done, uint32_t total, void* user);

typedef enum lc_ktx_encoding {
    LC_KTX_AS_IS = 0, /* zero: the cubemap's own format (RGBA8, RGBA16F or ASTC) */
    LC_KTX_ASTC_4x4,  /* compress an RGBA8 cubemap to ASTC LDR 4x4 blocks (8 bits a texel) */
    LC_KTX_ASTC_8x8,  /* compress an RGBA8 cubemap to ASTC LDR 8x8 blocks (2 bits a texel) */
    LC_KTX_ENCODING_COUNT,
    LC_KTX_ENCODING_FORCE_32BIT = 0x7FFFFFFF
} lc_ktx_encoding;

typedef struct lc_ktx_save_desc {
    const char* path;         /* required: the file to write (replaced if it exists) */
    lc_ktx_encoding encoding; /* 0 = LC_KTX_AS_IS */
    lc_progress_fn progress;  /* 0 = no progress reports */
    void* progress_user;
} lc_ktx_save_desc;

/* Saves every face and mip level of a cubemap as a KTX 1.1 file (the
 * GLES-native container). Works from the module's CPU copy, so it needs no
 * GL call. Errors: LC_ERROR_INVALID_HANDLE, LC_ERROR_INVALID_ARGUMENT (no
 * path, unknown encoding, ASTC from a non-RGBA8 cubemap), LC_ERROR_UNSUPPORTED
 * (an imported cubemap: the module holds no copy of it; ASTC from a module
 * built with LC_WITH_ASTCENC=OFF), LC_ERROR_IO (the
 * file cannot be written; the log names it). GL state touched: none. */
LC_API lc_result lc_cubemap_save_ktx(lc_context* ctx, lc_cubemap cubemap, const lc_ktx_save_desc* desc);

/* The file comes from a path or from the host's memory: exactly one of
 * path and data. Memory is read during lc_cubemap_load_ktx only, never kept. */
typedef struct lc_ktx_load_desc {
    const char* path;  /* the file; 0 = from data */
    const char* label; /* 0 = the path, or "KTX data" */
    const void* data;  /* the whole file's bytes (e.g. an Android asset); 0 = from path */
    size_t size;       /* bytes at data, not 0; 0 with data 0 */
} lc_ktx_load_desc;

/* Loads a KTX 1.1 cubemap (6 faces, any number of levels) in RGBA8,
 * RGBA16F or ASTC LDR 4x4/8x8. The header is validated before anything is
 * trusted or allocated: magic, endianness, format, dimensions (square,
 * 1..LC_MAX_IMAGE_SIZE), face and level counts, and every size field against the file's
 * length (the buffer's size, from memory). A file is read whole into memory
 * and parsed as data is. Errors: LC_ERROR_IO (missing, unreadable or
 * truncated file or data), LC_ERROR_INVALID_ARGUMENT (both or neither of
 * path and data, size 0 with data or a size without data; a malformed or
 * unsupported file: the log says which field), LC_ERROR_UNSUPPORTED (ASTC without
 * GL_KHR_texture_compression_astc_ldr), LC_ERROR_OUT_OF_MEMORY (the file's
 * or a level's buffer: the log line gives the size), then as
 * lc_cubemap_create.
 * GL state touched: as lc_cubemap_create. */
LC_API lc_result lc_cubemap_load_ktx(lc_context* ctx, const lc_ktx_load_desc* desc, lc_cubemap* out);

/* Writes level 0 of an RGBA8 cubemap as six PNG files,
 * "<path_prefix>_px.png", "_nx", "_py", "_ny", "_pz", "_nz", for people to
 * look at. Errors: as lc_cubemap_save_ktx (RGBA16F and ASTC cubemaps:
 * LC_ERROR_INVALID_ARGUMENT). GL state touched: none. */
LC_API lc_result lc_cubemap_save_png_faces(lc_context* ctx, lc_cubemap cubemap, const char* path_prefix);

/* ------------------------------------------------------------------------ */
/* Probes                                                                   */
/* ------------------------------------------------------------------------ */

typedef struct lc_probe {
    uint32_t id;
} lc_probe;

/* The proxy volume a probe's lookups are corrected against. */
typedef enum lc_proxy {
    /* Zero: none. The cubemap is taken as infinitely far: directions are
     * looked up as they are, which is right only at the capture point. */
    LC_PROXY_INFINITE = 0,
    /* An axis-aligned box: the ray from the shaded point is intersected with
     * the box and the direction from the capture point to the hit is looked
     * up ("local correction"). */
    LC_PROXY_BOX,
    /* An oriented box: the box [box_min, box_max] turned by `orientation`
     * about the capture point `position` (box_min and box_max are the box's
     * world coordinates before the turn, so the capture point rule is the
     * box's). Corrected as LC_PROXY_BOX, in the box's own frame. With a zero
     * orientation it is LC_PROXY_BOX. It may not be a light's shadow_probe. */
    LC_PROXY_OBB,
    /* A sphere: the ball of `sphere_radius` about `sphere_center`, with the
     * capture point `position` inside it or on it (anywhere there, not
     * necessarily at the centre). Corrected as the box is: the ray from the
     * shaded point is intersected with the sphere and the direction from the
     * capture point to the hit is looked up. Suits round rooms, domes and
     * halls whose walls are far from flat. It may not be a light's
     * shadow_probe (cubemap shadows are the box's alone). */
    LC_PROXY_SPHERE,
    LC_PROXY_COUNT,
    LC_PROXY_FORCE_32BIT = 0x7FFFFFFF
} lc_proxy;

/* Where a probe's reflections apply, for blending several probes per pixel
 * (lc_material.blending). Its shape is separate from the proxy: the proxy
 * says where the captured surfaces are, the influence where the probe should
 * be used, with a fall-off inside its boundary so that neighbouring probes
 * hand over smoothly. */
typedef enum lc_influence_shape {
    LC_INFLUENCE_NONE = 0, /* zero: the probe takes no part in blending */
    /* The box [box_min, box_max] of lc_influence, axis-aligned, world space. */
    LC_INFLUENCE_BOX,
    /* The sphere (sphere_center, sphere_radius) of lc_influence, world space. */
    LC_INFLUENCE_SPHERE,
    /* An oriented box: [box_min, box_max] of lc_influence turned by its
     * `orientation` about the probe's capture point `position`, as
     * LC_PROXY_OBB turns its box (so an oriented room's influence can be its
     * proxy's numbers). Its blend distances are along the box's own axes. */
    LC_INFLUENCE_OBB,
    LC_INFLUENCE_COUNT,
    LC_INFLUENCE_FORCE_32BIT = 0x7FFFFFFF
} lc_influence_shape;

/* Most probes one draw blends (LC_BLENDING_INFLUENCES). */
#define LC_MAX_BLENDED_PROBES 4

typedef struct lc_influence {
    lc_influence_shape shape; /* 0 = LC_INFLUENCE_NONE */
    float box_min[3]; /* with LC_INFLUENCE_BOX or _OBB: world space (before the turn); min < max on every axis */
    float box_max[3];
    float sphere_center[3]; /* with LC_INFLUENCE_SPHERE: world space */
    float sphere_radius;    /*   > 0 */
    /* World units >= 0, measured inward from each face of the box, in the
     * order -x, +x, -y, +y, -z, +z (the sphere uses [0], inward from its
     * surface): across that distance the probe's weight rises smoothly
     * (smoothstep) from 0 on the face to 1. 0 = a hard edge: full weight up
     * to and on the face (a floor on the box's bottom face is inside). Blend distances
     * of opposite faces may not add up to more than the box's extent. */
    float blend_distance[6];
    /* Where influences overlap, probes take their weight in order of
     * priority, highest first (equal priorities: the smaller volume first):
     * probe k gets w_k * (1 - the weight taken before it). Any integer. */
    int priority;
    /* Zero: the weight no probe takes at a pixel goes to the draw's fallback
     * (lc_material.environment, e.g. the sky). Non-zero: this probe is inside
     * a closed space, and its share of that leftover goes back to the probes
     * instead, so no sky leaks into the room. */
    int interior;
    /* With LC_INFLUENCE_OBB: the box's rotation about the probe's capture
     * point, a quaternion (x, y, z, w) of any non-zero length; all zero is
     * the identity. Other shapes ignore it, but it must be finite. */
    float orientation[4];
} lc_influence;

/* A probe: a cubemap, where it was captured, and what it shows. */
typedef struct lc_probe_desc {
    lc_cubemap cubemap; /* required */
    lc_proxy proxy;     /* 0 = LC_PROXY_INFINITE */
    float position[3];  /* capture point C, world space; inside or on the box (or sphere) of a local proxy */
    float box_min[3];   /* with LC_PROXY_BOX: the box, world space; min < max on every */
    float box_max[3];   /*   axis, extents at least 1e-6 of the largest one */
    const char* label;  /* 0 = "probe" */
    /* With LC_PROXY_OBB: the box's rotation about `position`, a quaternion
     * (x, y, z, w) of any non-zero length (normalised in double); all zero
     * is the identity (no turn). Other proxies ignore it, but it must be
     * finite. */
    float orientation[4];
    /* Where the probe applies when draws blend probes; zero = nowhere (it is
     * read only by draws that name it as their environment). A probe of any
     * local proxy (box, oriented box, sphere) may have one, of any shape; an
     * LC_PROXY_INFINITE probe may not (it is a blend's fallback instead). */
    lc_influence influence;
    /* With LC_PROXY_SPHERE: the sphere's centre (world space) and radius
     * (world units, > 0; the capture point must be no farther than this from
     * the centre). Zero (both) is no sphere, which LC_PROXY_SPHERE rejects;
     * other proxies ignore them, but they must be finite. */
    float sphere_center[3];
    float sphere_radius;
} lc_probe_desc;

/* Registers a probe. Validation: every value finite, the box's, the
 * orientation's and the sphere's too whatever the proxy (an infinite probe
 * ignores them, but NaN there is still a mistake); with a sphere, a radius
 * above zero and the capture point inside the sphere or on it; with a box or
 * an oriented box, min < max
 * on each axis, no extent below 1e-6 times the largest (probe space divides
 * by the largest half-extent, and a thinner axis would be lost in fp32's
 * rounding of the other coordinates there), and the capture
 * point inside the box or on its faces:
 * a capture point outside is rejected, since the lookup direction from C to
 * the hit would then leave through the wrong face. Errors:
 * LC_ERROR_INVALID_ARGUMENT, LC_ERROR_INVALID_HANDLE (cubemap),
 * LC_ERROR_LIMIT_REACHED. GL state touched: none. */
LC_API lc_result lc_probe_create(lc_context* ctx, const lc_probe_desc* desc, lc_probe* out);

/* Changes a probe (e.g. a moved box or a re-baked cubemap), validated as
 * lc_probe_create; on failure the probe keeps its old values. */
LC_API lc_result lc_probe_update(lc_context* ctx, lc_probe probe, const lc_probe_desc* desc);

/* Destroys a probe (not its cubemap). Errors: LC_ERROR_INVALID_HANDLE. */
LC_API lc_result lc_probe_destroy(lc_context* ctx, lc_probe probe);

/* ------------------------------------------------------------------------ */
/* The correction in the host's own shaders                                 */
/* ------------------------------------------------------------------------ */
/* An engine with its own materials calls the module's GLSL from its own
 * shaders: lc_shader_library_source() is the GLSL ES 3.00 text of the
 * functions the module's surface shaders run (the same files, installed
 * beside this header as localcube/glsl/), and lc_probe_get_shader_params()
 * fills, in host memory, the values they take, with the probe-space set-up
 * computed in double as the module's own draws compute it. The library
 * declares no uniform, no block and no precision: the host puts the values
 * where it likes (a std140 block laid out as lc_probe_shader_params is the
 * simplest) and sets its own precision before the text. A host whose
 * fragment stage is mediump also puts "#define LC_MEDIUMP 1" before it: the
 * shaded point is then clamped 1/256 inside the proxy (the params' clamp
 * bounds, 1e-4 inside, would round back onto the faces in fp16) and guards
 * against zero use fp16's smallest normal. That build is what glslang and
 * the fp16 emulation of the stability tests check. Per probe shape:
 *   vec3 lc_<shape>_proxy_shaded_point(vec3 p, lc_proxy proxy)
 *     the probe-space point brought inside the shape (per vertex is enough)
 *   vec3 lc_<shape>_proxy_lookup_direction(vec3 p, vec3 ray, lc_proxy proxy)
 *     the corrected cubemap direction (world orientation) for a ray leaving
 *     p (the ray in probe orientation, i.e. world but for LC_PROXY_OBB)
 * with <shape> box, obb or sphere (lc_infinite_lookup_direction returns the
 * ray). A refraction takes the same lookup, of the ray that
 *   bool lc_transmitted_ray(vec3 d, vec3 n, vec3 reflected, float ior, bool front, out vec3 leaving)
 * puts in `leaving`: the refracted ray, or `reflected` on total internal
 * reflection (it returns whether it refracted), for the unit view direction
 * d, the unit normal n toward the viewer (flipped on a back face) and
 * `front`, whether the viewer sees the front face (the ray then enters the
 * medium of index `ior`; else it leaves it). lc_schlick_fresnel(cos, ior)
 * weighs the reflection over it as lc_draw's LC_FRESNEL_SCHLICK does.
 * Cubemap shadows (a light's shadow probe, see lc_light_desc) take an
 * lc_cubemap_shadow_params, which lc_light_get_shader_params() fills:
 *   vec3 lc_cubemap_shadow_point(vec3 model_position, lc_cubemap_shadow_params s)
 *     the shaded point in the shadow probe's space, inside its box (per vertex)
 *   float lc_cubemap_shadow_visibility(samplerCube shadow_cubemap, vec3 p, lc_cubemap_shadow_params s)
 *     what the light's diffuse term is multiplied by (0 in shadow, 1 lit),
 *     blurred by the light's rule (softness, or the area-light rule)
 * and, to split that last one as LC_SHADOW_LOD_PER_VERTEX does (the LOD per
 * vertex, interpolated), lc_cubemap_shadow_direction(p, s, out distance),
 * lc_cubemap_shadow_lod(p, direction, distance, s) and
 * lc_cubemap_shadow_sample(shadow_cubemap, direction, lod, s).
 * Blending (LC_BLENDING_INFLUENCES) takes slots, struct lc_blend_slot:
 * lc_blend_take(slot, x, inout taken, inout interior) per probe in priority
 * order (taken and interior start at 0; it returns the probe's weight),
 * then lc_blend_finish(taken, interior, inout weights) the final weights
 * and the fallback's, and lc_blend_lookup(slot, x, ray) each probe's
 * corrected lookup (define LC_BLEND_SHAPES before the library for turned
 * influences and sphere or oriented-box probes), where x is the point in
 * the blend space (model_to_blend times the object-space position) and the
 * ray is in world orientation. lc_blend_get_shader_params() fills the slots
 * and model_to_blend, and says which probe each slot holds.
 * tests/gl/host_shader_test.cpp (reflection, refraction), the HostShadows
 * tests of tests/gl/shadow_test.cpp and the HostBlend tests of
 * tests/gl/blend_test.cpp are hosts that draw with it. */

/* GLSL struct lc_proxy, std140: a probe's proxy in its probe space. */
typedef struct lc_shader_proxy {
    float box_min[3], pad0;
    float box_max[3], pad1;
    float clamp_min[3], pad2; /* the box shrunk a hair: the shaded point is clamped into it */
    float clamp_max[3], pad3;
    float probe_to_world[3][4]; /* mat3, columns padded: the lookup's way back to world axes */
    float sphere_center[3];     /* LC_PROXY_SPHERE: its centre (the radius is 1 in probe space) */
    float sphere_clamp_radius;  /* 1 less the inside margin */
} lc_shader_proxy;

/* What a host's shader needs for one probe and one object, laid out as the
 * std140 block
 *   { mat4 model_to_probe; vec4 camera; lc_proxy proxy; }
 * so it may be copied into a uniform buffer as it is (208 bytes). */
typedef struct lc_probe_shader_params {
    float model_to_probe[16]; /* column-major: object space to the probe's space (capture point at the
                                 origin, over the proxy's size, turned into an OBB's axes), in double */
    float camera[4];          /* xyz: the camera position in the probe's space; w = 1 */
    lc_shader_proxy proxy;
} lc_probe_shader_params;

/* A light and its shadow probe as the host's shader takes them: the GLSL
 * struct lc_cubemap_shadow_params, std140, so it may be copied into a
 * uniform buffer as it is (240 bytes; a block holding it as its first
 * member, as the module's own does). Filled by lc_light_get_shader_params(). */
typedef struct lc_light_shader_params {
    float model_to_shadow_probe[16]; /* column-major: object space to the shadow probe's space (capture point
                                        at the origin, over the box's largest half-extent), in double */
    lc_shader_proxy proxy;           /* the shadow probe's box */
    float light[3];                  /* the light's position in the shadow probe's space */
    float softness;                  /* the light's softness: LOD per half-extent of distance to the box */
    float light_radius;              /* the light's radius in largest half-extents; > 0: the area-light rule */
    float lod_scale;                 /* cubemap size / (2 LC_FILTERED_LOD_ANGLE): blur angle to 2^LOD */
    float max_lod;                   /* the shadow cubemap's mip levels - 1 */
    float weight;                    /* 1; 0 while the light is inside the box, or the shadow
                                        probe's cubemap awaits its LC_BAKE_DEFERRED bake
                                        (visibility 1 then) */
    float nearest_level;             /* 1 with LC_SHADOW_LOD_NEAREST_LEVEL: whole levels only; else 0 */
    float pad[3];
} lc_light_shader_params;

/* GLSL struct lc_blend_slot, std140 (272 bytes): one blended probe, its
 * proxy and its influence, both reached from the blend-space point. */
typedef struct lc_blend_slot_params {
    lc_shader_proxy proxy; /* the probe's proxy in its probe space */
    float probe_offset[3]; /* probe-space point = blend point * probe_scale + probe_offset */
    float probe_scale;
    float influence_offset[3]; /* influence point = blend point * influence_scale + influence_offset */
    float influence_scale;
    float half_extent[3];           /* the influence box's, in influence units */
    float sphere;                   /* 1: the influence is a sphere of radius 1 */
    float inv_blend_low[3];         /* 1 / the blend distances of the -x, -y, -z faces (a sphere: [0]) */
    float interior;                 /* 1: lc_influence.interior */
    float inv_blend_high[3];        /* ... of the +x, +y, +z faces */
    float lod;                      /* the LOD of the roughness asked for, in this probe's cubemap */
    float influence_rotation[3][4]; /* LC_BLEND_SHAPES: world axes into a turned influence's (mat3, padded) */
    float sphere_proxy;             /* LC_BLEND_SHAPES: 1 where the proxy is a sphere */
    float pad[3];
} lc_blend_slot_params;

/* What a host's blending shader needs for one object, laid out as the
 * std140 block
 *   { mat4 model_to_blend; lc_blend_slot slot[LC_MAX_BLENDED_PROBES]; }
 * (1152 bytes); slots past the count are zero. */
typedef struct lc_blend_shader_params {
    float model_to_blend[16]; /* column-major: object space to the blend space (world less the first
                                 probe's capture point, over the largest probe's size), in double */
    lc_blend_slot_params slot[LC_MAX_BLENDED_PROBES];
} lc_blend_shader_params;

/* The GLSL ES 3.00 library, NUL-terminated, static (never freed). */
LC_API const char* lc_shader_library_source(void);

/* Fills *out for drawing an object with `model` (column-major, all zero =
 * identity; the host's model matrix) seen from `camera_position` (world)
 * against `probe`. Values of order 1 however far from the origin the world
 * is: the translation cancels in double before anything is rounded to
 * float. Errors: LC_ERROR_INVALID_HANDLE, LC_ERROR_INVALID_ARGUMENT (NULL
 * out, NaN or inf). GL state touched: none. */
LC_API lc_result lc_probe_get_shader_params(lc_context* ctx, lc_probe probe, const float model[16],
                                            const float camera_position[3], lc_probe_shader_params* out);

/* Fills *out for drawing an object with `model` (as above) blended between
 * `probes` (1..LC_MAX_BLENDED_PROBES probes with influences, each once), at
 * `roughness` (0..1; each slot's lod). The slots are in blend order (higher
 * influence.priority first, then the smaller volume), the order
 * lc_blend_take needs; slot_probes[k] is the probe of slot k, whose cubemap
 * the host binds for it (slots past the probes used get {0}; a probe whose
 * cubemap awaits its LC_BAKE_DEFERRED bake is left out). This is the blend
 * of lc_draw's LC_BLENDING_INFLUENCES with these probes and no fallback.
 * Errors: LC_ERROR_INVALID_HANDLE, LC_ERROR_INVALID_ARGUMENT (NULL probes,
 * out or slot_probes, a count of 0 or over LC_MAX_BLENDED_PROBES, a probe
 * without an influence or given twice, roughness outside [0, 1], NaN or
 * inf). GL state touched: none. */
LC_API lc_result lc_blend_get_shader_params(lc_context* ctx, const lc_probe* probes, uint32_t probe_count,
                                            const float model[16], float roughness, lc_blend_shader_params* out,
                                            lc_probe slot_probes[LC_MAX_BLENDED_PROBES]);

/* ------------------------------------------------------------------------ */
/* Textures                                                                 */
/* ------------------------------------------------------------------------ */

typedef struct lc_texture {
    uint32_t id;
} lc_texture;

typedef struct lc_texture_desc {
    lc_image image;    /* required: RGBA8, 1..LC_MAX_IMAGE_SIZE on each side */
    lc_mip_mode mips;  /* 0 = LC_MIPS_NONE */
    int clamp;         /* 0 = GL_REPEAT wrapping; non-zero = GL_CLAMP_TO_EDGE */
    const char* label; /* 0 = "texture" */
} lc_texture_desc;

/* Uploads a 2D RGBA8 texture (a material's base texture), keeping a CPU
 * copy for context loss. Errors: LC_ERROR_INVALID_ARGUMENT,
 * LC_ERROR_OUT_OF_MEMORY, LC_ERROR_LIMIT_REACHED, LC_ERROR_CONTEXT_LOST.
 * GL state touched: active texture, unit 0 2D binding, pixel store. */
LC_API lc_result lc_texture_create(lc_context* ctx, const lc_texture_desc* desc, lc_texture* out);

/* Destroys a texture. Errors: LC_ERROR_INVALID_HANDLE. */
LC_API lc_result lc_texture_destroy(lc_context* ctx, lc_texture texture);

/* ------------------------------------------------------------------------ */
/* Lights and shadows                                                       */
/* ------------------------------------------------------------------------ */

typedef struct lc_light {
    uint32_t id;
} lc_light;

/* A point light, and the two kinds of shadow it can cast.
 *
 * Cubemap shadows (the static scene): `shadow_probe` is a box probe whose
 * cubemap's alpha holds the static scene's opacity as seen from the capture
 * point (what lc_cubemap_bake writes: opaque 1, openings 0). For a shaded
 * point P the ray P -> light is intersected with the box at Q (in probe
 * space, with the same robust math as the reflections), and the alpha is
 * read along the corrected direction C -> Q at
 *     LOD = softness * |P - Q| / (the box's largest half-extent),
 * visibility = 1 - alpha. Distances are measured in half-extents so one
 * softness factor means the same for a 1 m and a 1 km room. The light is
 * meant to be outside the box (sunlight through windows, as in the seed);
 * while it is inside, the ray would meet it before the box, the technique
 * does not apply and cubemap shadows are off (visibility 1). Moving the
 * light needs no re-bake. Soft shadows need
 * a mip chain; LC_MIPS_FILTERED makes a LOD mean a blur angle.
 *
 * Area-light rule (radius > 0), instead of the softness factor: a sphere
 * of radius R casts, through the opening at Q, a disc of radius
 * R |P - Q| / |P - light| (similar triangles), which C sees under an angle
 * a = that / |Q - C|; the alpha is read at the LOD whose LC_MIPS_FILTERED
 * blur is a / 2, LOD = log2(a * size / (2 LC_FILTERED_LOD_ANGLE)). The
 * penumbra then grows with distance as a real one does, with no factor to
 * tune; it needs an LC_MIPS_FILTERED cubemap to mean what it says.
 *
 * Shadow map (dynamic objects): with shadow_map_size > 0 the light owns a
 * depth texture. lc_light_render_shadow_map() renders the casters' depth
 * into it through one perspective frustum from the light fitted to the
 * casters' bounding sphere: one pass instead of a cube map's six, and every
 * texel spent on the casters (a cube map would spread them over the whole
 * sphere of directions around the light). Receivers outside that frustum
 * cannot be shadowed by a caster and are lit. The map is sampled with
 * hardware depth comparison (GL_LINEAR, so each tap already weighs 2x2
 * texels) at 1, 4 or 16 taps; the depth is biased in the depth pass by
 * glPolygonOffset(shadow_map_slope_bias, shadow_map_bias), i.e. scaled with
 * the caster's slope as seen from the light.
 *
 * Lighting of a lit draw (lc_draw_desc.light):
 *     lit = base * (ambient + color * intensity * max(N.L, 0) * visibility)
 * with visibility = min(cubemap visibility, shadow map visibility): the
 * darker of the two, so a point in either shadow is in shadow. Surfaces
 * facing away from the light get no diffuse term at all. There is no
 * distance falloff (a distant light through windows). */
/* A softness to start from: the factor whose soft shadows measured closest
 * to a spherical area light (radius 0.25 m, 4-7 m away, through windows of
 * a 4 m room, with a 256^2 LC_MIPS_FILTERED bake; see the README's soft
 * shadow table). A larger light, or a larger cubemap, wants a larger one. */
#define LC_DEFAULT_SOFTNESS 1.5f

/* Which zeros of an lc_light_desc are meant as zero rather than "the
 * default": without its flag, a zero in that field means the default the
 * field's comment gives (so a zero-initialised desc keeps meaning a white
 * light of intensity 1 with the default biases); with it, the value is
 * used exactly as given, zero included. A flag changes nothing for a
 * non-zero value. */
typedef enum lc_light_flags {
    LC_LIGHT_EXPLICIT_COLOR = 1u << 0,                 /* all-zero color: a black light */
    LC_LIGHT_EXPLICIT_INTENSITY = 1u << 1,             /* intensity 0: the light is off */
    LC_LIGHT_EXPLICIT_SHADOW_MAP_BIAS = 1u << 2,       /* shadow_map_bias 0: no constant depth offset */
    LC_LIGHT_EXPLICIT_SHADOW_MAP_SLOPE_BIAS = 1u << 3, /* shadow_map_slope_bias 0: no slope-scaled offset */
    LC_LIGHT_FLAGS_FORCE_32BIT = 0x7FFFFFFF
} lc_light_flags;

/* How cubemap shadows evaluate and read their blur LOD (softness or
 * area-light rule), as flags; 0 = the rule at every fragment, read between
 * the two nearest mip levels (trilinear). Costs below are llvmpipe's, in
 * the bench's shadow room (rows cubemap_soft "lod per vertex", "nearest
 * level"; runs at load average 1-7, hence the spread), errors the mean
 * against the area-light truth (0-255).
 * - LC_SHADOW_LOD_PER_VERTEX: the rule at the vertices, interpolated; the
 *   fragment skips its arithmetic. 0.85-0.96x the frame, as close to the
 *   area light as per fragment on receivers tessellated to about a quarter
 *   of the box a side (1 m cells in a 4 m room: 1.45 against 1.52); over
 *   a few large triangles the penumbrae come out wrong (that room's
 *   2-triangle floor and walls: 2.6).
 * - LC_SHADOW_LOD_NEAREST_LEVEL: the LOD rounded to a whole level, one mip
 *   level read instead of two; blur widths then step by levels (1.64
 *   against 1.52), for 0.63-0.90x the frame where the sampler skips the
 *   second level of a whole LOD (llvmpipe does; on a GPU the gain depends
 *   on its trilinear rate, unmeasured).
 * Both together on the 1 m cells: 0.67-0.83x the per-fragment frame, 1.58. */
typedef enum lc_shadow_lod {
    LC_SHADOW_LOD_PER_FRAGMENT = 0,        /* no flag: the rule at every fragment, trilinear */
    LC_SHADOW_LOD_PER_VERTEX = 1u << 0,    /* the rule at the vertices, interpolated */
    LC_SHADOW_LOD_NEAREST_LEVEL = 1u << 1, /* the nearest mip level only */
    LC_SHADOW_LOD_FORCE_32BIT = 0x7FFFFFFF
} lc_shadow_lod;

typedef struct lc_light_desc {
    float position[3];           /* world space */
    float color[3];              /* linear RGB in [0, 1]; all zero = white
                                      (black with LC_LIGHT_EXPLICIT_COLOR) */
    float intensity;             /* >= 0, multiplies color; 0 = 1 (0 with LC_LIGHT_EXPLICIT_INTENSITY) */
    lc_probe shadow_probe;       /* {0} = no cubemap shadows; else a box probe (see above) */
    float softness;              /* >= 0; LOD per half-extent of distance to the box (see above);
                                      0 = hard (LOD 0) */
    float radius;                /* >= 0, world units. > 0: the light is a sphere of this radius
                                      and cubemap shadows take their blur from it (see above),
                                      ignoring softness; 0 = the softness rule */
    uint32_t shadow_map_size;    /* 0 = no shadow map; else 16..4096 texels a side */
    uint32_t shadow_map_taps;    /* PCF taps: 1, 4 or 16; 0 = 4 */
    float shadow_map_bias;       /* polygon-offset units; 0 = 4 (0 with LC_LIGHT_EXPLICIT_SHADOW_MAP_BIAS) */
    float shadow_map_slope_bias; /* polygon-offset factor; 0 = 2 (0 with
                                      LC_LIGHT_EXPLICIT_SHADOW_MAP_SLOPE_BIAS) */
    const char* label;           /* 0 = "light" */
    uint32_t flags;              /* lc_light_flags; 0 = every zero above means its default */
    uint32_t shadow_lod;         /* (0.4.0, last so older fields keep their offsets) lc_shadow_lod
                                      flags: where the cubemap shadow's LOD is computed and how it
                                      is read; 0 = per fragment, trilinear */
} lc_light_desc;

/* Registers a light (and, with shadow_map_size, allocates its depth texture
 * and framebuffer; the map starts empty, i.e. nothing shadowed). Validation:
 * finite values, colour in [0, 1], intensity and softness >= 0, a box
 * shadow probe, a shadow_map_size of 0 or 16..4096, taps 0, 1, 4 or 16,
 * no bit of shadow_lod outside lc_shadow_lod, no flag outside lc_light_flags.
 * Errors: LC_ERROR_INVALID_ARGUMENT, LC_ERROR_INVALID_HANDLE (shadow_probe),
 * LC_ERROR_UNSUPPORTED (no depth texture format), LC_ERROR_OUT_OF_MEMORY,
 * LC_ERROR_LIMIT_REACHED, LC_ERROR_CONTEXT_LOST. GL state touched: active
 * texture, unit 0 2D binding, framebuffer bindings, pixel store. */
LC_API lc_result lc_light_create(lc_context* ctx, const lc_light_desc* desc, lc_light* out);

/* Changes every setting of a light, validated as lc_light_create; on failure
 * the light keeps its old values. A changed shadow_map_size reallocates the
 * map (then empty); anything else changes uniforms only. */
LC_API lc_result lc_light_update(lc_context* ctx, lc_light light, const lc_light_desc* desc);

/* Moves a light: the cheap per-frame call. No GL call, no allocation, no
 * new shader variant; cubemap shadows follow at once, a shadow map on the
 * next lc_light_render_shadow_map. Errors: LC_ERROR_INVALID_HANDLE,
 * LC_ERROR_INVALID_ARGUMENT (NULL or non-finite position). */
LC_API lc_result lc_light_set_position(lc_context* ctx, lc_light light, const float position[3]);

/* Destroys a light and its shadow map. Errors: LC_ERROR_INVALID_HANDLE. */
LC_API lc_result lc_light_destroy(lc_context* ctx, lc_light light);

/* A dynamic object that casts shadow-map shadows this frame. */
typedef struct lc_shadow_caster {
    lc_mesh mesh;    /* required */
    float model[16]; /* object to world, column-major; all zero = identity; mirroring ones need
                        nothing more: both faces cast */
} lc_shadow_caster;

/* Renders the casters' depth from the light into its shadow map (call after
 * moving the light or the casters, before the lit draws). With no casters
 * the map is marked empty and lit draws skip it. Where the light lies
 * inside the casters' bounding sphere no frustum fits: the map is marked
 * empty and a warning is logged once. The frustum, its depth texture and
 * framebuffer are reused: no allocation.
 * Errors: LC_ERROR_INVALID_HANDLE (light, a mesh), LC_ERROR_INVALID_ARGUMENT
 * (casters NULL with a count, NaN in a model matrix, a light without a
 * shadow map), LC_ERROR_SHADER, LC_ERROR_CONTEXT_LOST. GL state touched:
 * program, vertex array, framebuffer, viewport, raster (incl. polygon
 * offset), clear values, uniform buffers. */
LC_API lc_result lc_light_render_shadow_map(lc_context* ctx, lc_light light, const lc_shadow_caster* casters,
                                            uint32_t caster_count);

/* The shadow map's GL depth texture name (0 without one or while lost), for
 * debugging views. Errors: LC_ERROR_INVALID_HANDLE, LC_ERROR_INVALID_ARGUMENT. */
LC_API lc_result lc_light_shadow_map_texture(lc_context* ctx, lc_light light, uint32_t* out_gl_texture);

/* Fills *out for a host's own shader drawing an object with `model`
 * (column-major, all zero or NULL = identity; the host's model matrix) lit
 * by `light` with cubemap shadows, as lc_draw's would be ("The correction
 * in the host's own shaders"): the light's shadow probe, its cubemap's size
 * and levels, the light's softness rule and lc_shadow_lod's nearest level
 * (LC_SHADOW_LOD_PER_VERTEX is the host's own choice of where it calls the
 * library's functions). Values of order 1 however far from the origin the
 * world is: the set-up is computed in double. Errors:
 * LC_ERROR_INVALID_HANDLE (light, its shadow probe or that probe's
 * cubemap), LC_ERROR_INVALID_ARGUMENT (NULL out, NaN or inf in model, a
 * light without a shadow_probe, a shadow probe no longer LC_PROXY_BOX).
 * GL state touched: none (no GL call). */
LC_API lc_result lc_light_get_shader_params(lc_context* ctx, lc_light light, const float model[16],
                                            lc_light_shader_params* out);

/* ------------------------------------------------------------------------ */
/* Drawing                                                                  */
/* ------------------------------------------------------------------------ */

/* Most texture units one draw binds (units 0 .. LC_MAX_TEXTURE_UNITS-1). */
#define LC_MAX_TEXTURE_UNITS 8

/* Whether reflection is mixed into refraction by the Fresnel term. */
typedef enum lc_fresnel {
    /* Zero: Schlick's approximation, F = F0 + (1 - F0)(1 - cos)^5 with
     * F0 = ((ior - 1) / (ior + 1))^2, F weighting reflection over refraction. */
    LC_FRESNEL_SCHLICK = 0,
    /* Refraction alone (total internal reflection still gives the reflection). */
    LC_FRESNEL_NONE,
    LC_FRESNEL_COUNT,
    LC_FRESNEL_FORCE_32BIT = 0x7FFFFFFF
} lc_fresnel;

/* Where a box probe's lookups are corrected: the speed/accuracy knob of
 * local correction. */
/* Which probes a draw's environment term reads. */
typedef enum lc_blending {
    /* Zero: lc_material.environment alone, wherever the draw is. */
    LC_BLENDING_NONE = 0,
    /* Up to LC_MAX_BLENDED_PROBES probes blended per pixel by their
     * influence volumes (lc_influence), with lc_material.environment as the
     * fallback that takes the weight they leave (an LC_PROXY_INFINITE probe,
     * e.g. the sky, or {0}: the base colour takes it). Which probes: those
     * of lc_draw_desc.blend_probes, or if that is all zero, the registered
     * probes whose influence the draw's world bounds (the mesh's bounding
     * sphere under the model matrix) touch, by priority; past
     * LC_MAX_BLENDED_PROBES the lowest are left out (a warning names them,
     * the first time a context's draw drops any). A draw that touches no
     * influence reads the fallback alone; one that lies where a single
     * probe has full weight reads that probe alone, with no blending code.
     * Blended probes are corrected per fragment, each against its own proxy:
     * boxes, oriented boxes and spheres mix in one draw (one whose probes
     * are all LC_PROXY_BOX with no LC_INFLUENCE_OBB compiles no turn and no
     * sphere lookup). material.correction then applies only to a probe read
     * alone; blended probes are read at the LOD of material.roughness. Host
     * geometry needs blend_probes (it has no bounds). */
    LC_BLENDING_INFLUENCES,
    LC_BLENDING_COUNT,
    LC_BLENDING_FORCE_32BIT = 0x7FFFFFFF
} lc_blending;

typedef enum lc_correction {
    /* Zero: every fragment intersects its own ray with the box. Exact up to
     * the cubemap's resolution. */
    LC_CORRECTION_PER_FRAGMENT = 0,
    /* Each vertex does, and the corrected directions are interpolated: the
     * fragment stage only samples. Cheaper; right where the correction is
     * close to linear across a triangle (a finely tessellated or distant
     * surface), wrong across large triangles near the box (a floor of two
     * triangles). Which side of a surface the camera sees is judged per
     * vertex from its normal. */
    LC_CORRECTION_PER_VERTEX,
    LC_CORRECTION_COUNT,
    LC_CORRECTION_FORCE_32BIT = 0x7FFFFFFF
} lc_correction;

/* How a rough material's blur is chosen (lc_material.glossy). */
typedef enum lc_glossy {
    /* Zero: one LOD for the whole draw, the LC_MIPS_FILTERED level of the
     * roughness's GGX lobe (see lc_material.roughness). Right where the
     * reflected ray's hit on the proxy is as far from the shaded point as
     * from the capture point. */
    LC_GLOSSY_FILTERED_LEVEL = 0,
    /* Distance-based roughness (the Frostbite / HDRP form): per fragment,
     * the lobe leaving the shaded point P meets the proxy at Q, and the
     * capture point C sees that patch |P - Q| / |Q - C| times as wide, so the
     * LOD is the level above plus log2(min(|P - Q| / |Q - C|, 1)), clamped to
     * [0, levels - 1]: sharper where the reflected surface is close. As in
     * Frostbite's form, the lobe only narrows (uncapped, a wide lobe came out
     * worse than the plain level: the README's glossy table). Only with a
     * local proxy (box or oriented box), a
     * roughness above 0, LC_CORRECTION_PER_FRAGMENT and no blending
     * (LC_BLENDING_INFLUENCES reads each probe at the level above);
     * otherwise the draw is the same as with 0. One more variant bit: only such draws compile
     * it. */
    LC_GLOSSY_DISTANCE,
    LC_GLOSSY_COUNT,
    LC_GLOSSY_FORCE_32BIT = 0x7FFFFFFF
} lc_glossy;

/* How far a refracted ray travels inside the object before it leaves
 * (lc_material.solid): the speed/accuracy knob of solid glass. */
typedef enum lc_solid {
    /* Zero: one interface. The surface is a thin boundary: the ray refracts
     * once and looks the probe up from the shaded point (water, a window, or
     * a hollow object drawn as two passes). */
    LC_SOLID_NONE = 0,
    /* Two interfaces, the object taken to be, at each shaded point, a sphere
     * of diameter lc_material.thickness touching the surface there: the
     * refracted ray crosses it in a chord of thickness * cos(refracted angle),
     * refracts out where it meets the sphere's far side, and the probe is
     * looked up from that exit point. Exact for a sphere of that diameter
     * (a sphere refracts a ray out at the angle it took in: no total internal
     * reflection); no extra pass. */
    LC_SOLID_SPHERE,
    /* Two interfaces through a slab of lc_material.thickness whose far side
     * is parallel to the surface at the shaded point: the ray leaves
     * parallel to the view ray, displaced (a pane of glass, an ice sheet);
     * no extra pass. */
    LC_SOLID_SLAB,
    /* Two interfaces through the object's own shape: before the draw,
     * lc_draw renders the object's back faces (their normals and depths)
     * into a target the size of the host's viewport (16 bytes a pixel, kept
     * by the context for the next such draw), and each front fragment
     * marches its refracted ray through that depth layer (16 steps, then 6
     * of bisection, over lc_material.thickness, world units: make it the
     * object's longest chord) to where it passes the nearest back face, and
     * refracts out there by that face's normal (after Wyman 2005, "An
     * approximate image-space approach for interactive refraction").
     * Where the exit reflects totally, the ray reflects once and marches
     * again; where it would reflect a second time, or leaves through a
     * front face (which the layer does not hold: past the object's pixels,
     * or beyond the march), it leaves from where the march ends along the
     * ray it has then. Only the nearest back face is seen: a ray that
     * would leave and re-enter a concave object leaves at its first exit.
     * The draw must cover the viewport it renders into (the pass reads
     * GL_VIEWPORT). */
    LC_SOLID_BACK_FACES,
    LC_SOLID_COUNT,
    LC_SOLID_FORCE_32BIT = 0x7FFFFFFF
} lc_solid;

/* What a surface looks like. The features used choose the shader variant:
 * a material with no environment compiles no cubemap code, one without ior
 * no refraction code, a probe without a box no correction code.
 *
 * colour = mix(base, environment_term, reflectivity), where
 * environment_term is the reflection when ior is 0, else
 * mix(refraction, reflection, F) with F per `fresnel`. */
typedef struct lc_material {
    float base_color[3];      /* RGB in [0, 1]; multiplied by base_texture if set; zero = black */
    lc_texture base_texture;  /* {0} = none; sampled at the mesh's texcoords */
    lc_probe environment;     /* {0} = no environment term */
    float reflectivity;       /* 0..1 weight of the environment term over the base; with
                                an environment only; zero = base only (no cubemap code) */
    float roughness;          /* 0..1, the GGX roughness: the microfacet normals follow GGX with
                                alpha = roughness^2. The cubemap is read at the LC_MIPS_FILTERED
                                level whose Gaussian lobe (see LC_FILTERED_LOD_ANGLE) has the
                                median angle of GGX's reflected lobe seen along the normal
                                (directions below the surface left out): sigma =
                                2 atan(alpha / sqrt(1 + 2 alpha^2)) / sqrt(2 ln 2) radians
                                (about 1.7 alpha),
                                LOD = log2(sigma * size / LC_FILTERED_LOD_ANGLE), clamped to
                                [0, levels - 1] (0.3 on a 256^2 chain: LOD 5.3). An
                                LC_MIPS_GENERATE chain is read at the same LOD, but its box-
                                filtered levels are not calibrated to an angle; a cubemap without
                                mips reads level 0. Zero = mirror (level 0, no LOD code).
                                See `glossy` for the per-fragment form */
    float ior;                /* index of refraction of the surface's inside relative to the
                                camera's side (1.33 water, 1.5 glass); 0 = opaque, no
                                refraction; otherwise 1/4..4. Front faces refract with
                                eta = 1/ior, back faces (seen from inside) with eta = ior */
    lc_fresnel fresnel;       /* with ior: 0 = Schlick mixing */
    int double_sided;         /* 0 = back faces culled (counter-clockwise front in object space,
                                as lc_draw_desc.model says) */
    float transparency;       /* 0..1; alpha written = 1 - transparency (what a bake stores
                                as the scene's transparency); zero = opaque, alpha 1 */
    lc_correction correction; /* with a box, oriented-box or sphere probe: 0 = per fragment */
    lc_blending blending;     /* 0 = environment alone; LC_BLENDING_INFLUENCES: blended probes,
                                environment the fallback */
    lc_glossy glossy;         /* (0.4.0) with roughness > 0: 0 = LC_GLOSSY_FILTERED_LEVEL, one LOD
                                per draw */
    /* (0.4.0) Solid glass, with ior: zero = one interface. A solid refracts
     * twice where its front faces are seen (back faces, the eye inside it,
     * refract once). Solid and dispersive glass is drawn unlit (glass has no
     * diffuse term) from one probe corrected per fragment: with a light,
     * LC_CORRECTION_PER_VERTEX or LC_BLENDING_INFLUENCES it is an error. */
    lc_solid solid;
    float thickness;  /* (0.4.0) with a solid: world units, > 0 (the sphere's diameter, the slab's
                        thickness, how far LC_SOLID_BACK_FACES marches); otherwise 0 */
    float dispersion; /* (0.4.0) with ior: glTF's KHR_materials_dispersion, 20 / Abbe number, in
                        [0, 10] (0.33 crown glass, 0.36 water and diamond, 0.63 polycarbonate).
                        The red, green and blue channels refract each with its own index:
                        ior - h, ior, ior + h with h = (ior - 1) * 0.025 * dispersion, the red
                        one kept at least 1 where ior is (for ior < 1, the inside the less dense
                        side, h is negative, as the formula gives). Three lookups instead of one; the
                        Fresnel term and total internal reflection are the green channel's.
                        Zero = none: one lookup, no dispersion code */
} lc_material;

/* Vertex attribute locations of a host's own vertex array (see lc_draw_desc). */
#define LC_ATTRIB_POSITION 0 /* vec3, object space */
#define LC_ATTRIB_NORMAL 1   /* vec3 */
#define LC_ATTRIB_TEXCOORD 2 /* vec2, only read with a base texture */

/* The host's own geometry instead of a registered mesh: a vertex array
 * object whose attributes follow LC_ATTRIB_* (and, indexed, whose element
 * buffer is bound in it). Drawn as GL_TRIANGLES. The module cannot check
 * the host's normals: where one is zero or too short to normalise (squared
 * length under 1e-30, or opposite normals interpolated to zero inside a
 * triangle), the shaders take a normal toward the camera instead, so it
 * gives no NaN (the face is lit as if it faced the camera and mirrors what
 * lies behind the camera). */
typedef struct lc_host_geometry {
    uint32_t vertex_array;    /* 0 = not used: draw lc_draw_desc.mesh */
    uint32_t count;           /* vertices (or indices) to draw, a multiple of 3 */
    lc_index_type index_type; /* 0 = non-indexed */
} lc_host_geometry;

/* Which of the light's shadows a lit draw leaves out (e.g. a dynamic object
 * that should not shadow itself through the shadow map). Leaving a shadow
 * out also leaves its code out of the shader variant. */
typedef enum lc_shadow_flags {
    LC_SHADOWS_NO_CUBEMAP = 1u << 0,    /* ignore the light's shadow probe */
    LC_SHADOWS_NO_SHADOW_MAP = 1u << 1, /* ignore the light's shadow map */
    LC_SHADOW_FLAGS_FORCE_32BIT = 0x7FFFFFFF
} lc_shadow_flags;

/* One mesh drawn with one material. Matrices are column-major 4x4, as
 * glUniformMatrix4fv takes them with transpose = GL_FALSE. */
typedef struct lc_draw_desc {
    lc_mesh mesh;                   /* a registered mesh, or {0} with host_geometry */
    lc_host_geometry host_geometry; /* zero = draw `mesh` */
    lc_material material;
    float model[16];           /* object to world; all zero = identity. One that mirrors (a negative
                                 determinant, e.g. a scale of -1 on x) turns the winding over, so
                                 the draw takes clockwise on screen as front (glFrontFace(GL_CW)):
                                 the faces counter-clockwise in object space stay the front ones,
                                 as glTF asks of loaders */
    float view_projection[16]; /* world to clip; required (all zero is an error) */
    float camera_position[3];  /* world space; the eye the reflections are seen from */
    lc_light light;            /* {0} = unlit: the base colour as it is; else lit (see lc_light_desc) */
    float ambient[3];          /* with a light: ambient light, linear RGB >= 0 */
    uint32_t shadows;          /* lc_shadow_flags; 0 = every shadow the light casts */
    /* With LC_BLENDING_INFLUENCES: the probes to consider, instead of every
     * registered one; each must have an influence, none twice; unused
     * entries {0}. A mesh draw still leaves out those whose influence its
     * bounds do not touch (they would weigh 0 there); host geometry blends
     * them all. All {0} = every registered probe with an influence. */
    lc_probe blend_probes[LC_MAX_BLENDED_PROBES];
} lc_draw_desc;

/* Draws into the currently bound draw framebuffer, with the host's viewport,
 * depth test on (GL_LEQUAL, writes on), no blending, culling per material,
 * the front face counter-clockwise, or clockwise for a mirroring model matrix
 * (see lc_draw_desc.model; gl_FrontFacing, which picks a refraction's side,
 * follows the same rule).
 * With a box probe every lookup is locally corrected: the shaded point,
 * taken relative to the capture point and divided by the box's largest
 * half-extent (so the fragment stage sees values of order 1 whatever the
 * world coordinates or box size), is clamped a hair inside the box at each
 * vertex; per fragment, the plane the ray leaves through is found by
 * comparing products, with no division and no epsilon, so no infinity or
 * NaN ever arises; and the direction from the capture point to the ray's
 * exit from the box is looked up. The same math, in C++, is what the tests
 * hold the shaders to. Because the clamp is per vertex, a triangle that
 * leaves the box is shaded, inside the box too, at points interpolated from
 * its clamped corners (a floor larger than the box, as 2 triangles, looks
 * squeezed into it): cut such geometry at the box's faces, or into cells.
 * A sphere probe is the same with the sphere for the box (probe space is
 * then divided by its radius, and the shaded point is brought a hair inside
 * the sphere at each vertex; the sphere is convex too).
 * A blending draw (LC_BLENDING_INFLUENCES) clamps per fragment instead, into
 * each blended probe's box, so its triangles may be of any size.
 * Errors: LC_ERROR_INVALID_ARGUMENT (desc NULL, NaN in a matrix or colour,
 * a material value out of its range, zero view_projection, both or neither
 * of mesh and host geometry; blending: a fallback that is not
 * LC_PROXY_INFINITE, a blend_probes entry without an influence or named
 * twice, host geometry without blend_probes), LC_ERROR_INVALID_HANDLE (mesh,
 * light, probe or its cubemap, texture, a blend_probes entry), LC_ERROR_SHADER,
 * LC_ERROR_OUT_OF_MEMORY (the allocator refused the program cache's room for
 * the draw's new variant: nothing is built, a later draw tries again),
 * LC_ERROR_CONTEXT_LOST (also for an imported cubemap not yet set again after
 * a loss).
 * LC_ERROR_UNSUPPORTED (LC_SOLID_BACK_FACES where its RGBA32UI target
 * cannot be rendered).
 * GL state touched: program, vertex array, textures (units 0 environment or
 * fallback, 1 base texture, 2 shadow probe's cubemap, 3 shadow map, 4-7 the
 * blended probes, 4 solid glass's back faces), raster, uniform buffers; none
 * of it restored between lc_begin() and lc_end(). With LC_SOLID_BACK_FACES
 * also the draw framebuffer binding, the viewport and the clear depth
 * (and, when the viewport's size changes, the renderbuffer binding and the
 * pixel store), restored by the draw itself, in a pass too (the draw itself
 * goes to the host's framebuffer and viewport, whatever the restore mode). */
LC_API lc_result lc_draw(lc_context* ctx, const lc_draw_desc* desc);

/* One save and restore of the host's state for many draws. lc_begin() saves
 * every group lc_draw touches (program, vertex array, textures of units
 * 0..LC_MAX_TEXTURE_UNITS-1, raster, uniform buffers); each lc_draw until
 * lc_end() then saves and restores nothing, and lc_end() restores what
 * lc_begin() saved. Between them the state of those groups is the module's:
 * GL calls of the host's own in between must set whatever of it they rely
 * on. Every other call inside a pass (shadow maps, bakes, creation)
 * still restores what it changes, so the host's framebuffer and viewport
 * stay bound for the draws. Passes do not nest. With
 * LC_CONTEXT_SKIP_STATE_RESTORE both only check their pairing.
 * lc_begin errors: LC_ERROR_INVALID_ARGUMENT (ctx NULL; a pass already open:
 * it stays open as it was), LC_ERROR_CONTEXT_LOST. lc_end errors:
 * LC_ERROR_INVALID_ARGUMENT (ctx NULL; no pass open). After a context loss
 * inside a pass, lc_end() closes it and restores nothing (see
 * lc_context_lost). */
LC_API lc_result lc_begin(lc_context* ctx);
LC_API lc_result lc_end(lc_context* ctx);

/* ------------------------------------------------------------------------ */
/* Programs ahead of time: lc_prepare and the program-binary cache          */
/* ------------------------------------------------------------------------ */

/* The first lc_draw of each shader variant (a combination of the features a
 * draw uses) compiles and links its program inside the call: tens to
 * hundreds of milliseconds each on a software or mobile driver, a hitch in
 * the first frame. These calls move that work to a time the host picks, and
 * let the host keep the driver's compiled programs from one run to the next.
 *
 * lc_prepare builds now every program the draws draws[0..count-1] will
 * need, so that drawing them compiles nothing. Each desc is checked, its
 * objects looked up and its variant chosen exactly as lc_draw does for it
 * (the same code), with one difference: a light's shadow map counts as
 * rendered, as it will be when a frame renders it before its draws (a light
 * with a shadow map also gets the shadow depth pass built). Then each desc
 * is drawn once into a 1x1 target of the module's own (RGBA8, depth 24,
 * made and deleted within the call): many drivers, llvmpipe among them,
 * generate a program's code for a state at its first draw, not at its link,
 * and this moves that work here too (a host framebuffer of other formats
 * may still pay some of it at its first frame). The host's framebuffer is
 * not drawn to. Programs already built are kept; count 0 does nothing
 * (draws may then be NULL). Every desc is checked before anything is built: a bad one
 * fails the call with lc_draw's error for it and one log line,
 * "lc_prepare: draws[<index>]: " followed by the line lc_draw would log, and
 * nothing is built. Errors: LC_ERROR_INVALID_ARGUMENT (ctx NULL; draws NULL
 * with count > 0; a desc lc_draw rejects so), LC_ERROR_INVALID_HANDLE (a
 * desc's), LC_ERROR_SHADER (a variant failed to build; its info log is
 * logged), LC_ERROR_OUT_OF_MEMORY (the allocator refused the resolved descs
 * or the program cache's room for a variant: the programs built before it
 * stay), LC_ERROR_CONTEXT_LOST. GL state touched: program, framebuffer,
 * viewport, renderbuffer (restored, in a pass too) and, for the warm-up
 * draws, what lc_draw touches (restored as lc_draw restores it). */
LC_API lc_result lc_prepare(lc_context* ctx, const lc_draw_desc* draws, uint32_t count);

/* The program-binary cache. Where the GL driver lists a program binary
 * format (GL_NUM_PROGRAM_BINARY_FORMATS > 0; Mesa lists one only while its
 * own shader cache is on), lc_program_cache_save writes every program the
 * context has built into one blob of bytes that is the host's to store (a
 * file, an Android app's files directory), and lc_program_cache_load gives
 * them to a later context, which then draws them without compiling. The
 * blob starts with a header (magic, layout version, LC_API_VERSION, a hash
 * of the driver's vendor, renderer and version strings) and holds, per
 * program, its variant key, the hash of the GLSL it was built from, its
 * length and a checksum.
 *
 * lc_program_cache_save: with data NULL, sets *out_size to the bytes the
 * blob needs and writes nothing; else writes the blob into data (capacity
 * bytes) and sets *out_size to its size. The size stays right as long as no
 * program is built between the two calls. A program the driver does not
 * give out is left out (it is compiled again next time). Errors:
 * LC_ERROR_INVALID_ARGUMENT (ctx or out_size NULL; capacity less than the
 * blob: *out_size is the size it needs, nothing is written),
 * LC_ERROR_UNSUPPORTED (the driver lists no binary format: *out_size is 0),
 * LC_ERROR_OUT_OF_MEMORY (the allocator refused the programs' binaries or
 * the blob: *out_size is 0), LC_ERROR_CONTEXT_LOST. One log line with each
 * error. GL state touched: none. */
LC_API lc_result lc_program_cache_save(lc_context* ctx, void* data, size_t capacity, size_t* out_size);

/* lc_program_cache_load: takes the programs of a blob lc_program_cache_save
 * wrote; *out_loaded (if not NULL) is how many it took. The blob is checked
 * whole before the driver sees any of it: one from another module version
 * or driver, built from other shader sources (another variant set), cut
 * short, with bytes after its end or with any byte corrupted is rejected
 * with one warning line and nothing is taken; a program the driver itself
 * refuses is skipped (one warning line for all of them). Either way the
 * result is LC_OK and every program not taken is compiled when a draw
 * needs it, as without a cache: a bad blob costs time, never a draw. Where
 * the driver lists no binary format it takes nothing (one warning line).
 * Programs already built are kept. Call it once the context is made,
 * before lc_prepare and the first draws. Errors: LC_ERROR_INVALID_ARGUMENT
 * (ctx or data NULL, size 0), LC_ERROR_OUT_OF_MEMORY (the allocator refused
 * the table of the blob's programs: one error line, nothing is taken),
 * LC_ERROR_CONTEXT_LOST. GL state touched: program (restored). */
LC_API lc_result lc_program_cache_load(lc_context* ctx, const void* data, size_t size, uint32_t* out_loaded);

/* What the context has built and what it holds. The program counts are
 * since lc_context_create; a context loss keeps them (lc_context_restored's
 * rebuilds add to them). The byte figures are of the objects alive now. */
typedef struct lc_context_stats {
    uint32_t programs;         /* programs held now: shader variants and the shadow depth pass */
    uint32_t programs_linked;  /* programs linked from compiled shaders (glLinkProgram calls) */
    uint32_t programs_loaded;  /* programs taken from a blob (lc_program_cache_load) */
    uint32_t shaders_compiled; /* shader stages compiled (glCompileShader calls); variants share stages */
    /* (0.4.0) CPU bytes of the copies kept for context loss, from the
     * host's allocator: meshes' vertex and index arrays, cubemaps' faces
     * and mip levels (0 for imported and LC_CUBEMAP_NO_CPU_COPY ones),
     * textures' pixels. Not counted: the context's own block, labels and
     * other small bookkeeping. */
    uint64_t cpu_bytes_meshes;
    uint64_t cpu_bytes_cubemaps;
    uint64_t cpu_bytes_textures;
    /* (0.4.0) Estimated GPU bytes: what the module's textures and buffers
     * hold at their formats (every level of a cubemap, a texture's mip
     * chain at 4/3 of level 0, vertex and index buffers, a light's depth
     * map at 4 bytes a texel), not what a driver adds for alignment,
     * compression or copies of its own. Imported cubemaps are the host's
     * and count 0; so does every object while the context is lost, and an
     * LC_CUBEMAP_NO_CPU_COPY cubemap until it is re-supplied. Programs and
     * the module's small uniform buffers are not counted. */
    uint64_t gpu_bytes_meshes;
    uint64_t gpu_bytes_cubemaps;
    uint64_t gpu_bytes_textures;
    uint64_t gpu_bytes_lights;
} lc_context_stats;

/* Fills *out. Works on a lost context too. Errors: LC_ERROR_INVALID_ARGUMENT
 * (ctx or out NULL). GL state touched: none. */
LC_API lc_result lc_context_get_stats(const lc_context* ctx, lc_context_stats* out);

/* ------------------------------------------------------------------------ */
/* Baking: the generation stage                                             */
/* ------------------------------------------------------------------------ */

/* Draws the host's scene into one cubemap face. The module has bound the
 * face's framebuffer (colour and depth, cleared) and set the viewport; the
 * host draws with `view` and `projection` (column-major; 90 degree field of
 * view, the GL cubemap face orientation), and writes its transparency to
 * alpha (opaque 1, openings 0). It may change any state of the list in "The
 * host's GL state" above: the module restores the host's state after the
 * last face, not between faces. GL errors it leaves pending are logged as
 * the host's (see there), never failing the bake. */
typedef void (*lc_bake_face_fn)(lc_cube_face face, const float view[16], const float projection[16], void* user);

/* Static scene geometry the module draws itself: a mesh with an unlit
 * material (base colour and texture; `transparency` gives its alpha). */
typedef struct lc_bake_item {
    lc_mesh mesh;         /* required */
    lc_material material; /* base_color, base_texture, transparency and double_sided are used
                              and checked as lc_draw checks them; the rest is ignored */
    float model[16];      /* object to world, finite; all zero = identity; a mirroring one flips
                              the front face as in lc_draw_desc.model */
    /* (0.4.0) A lit bake: with a light, the item is drawn as lc_draw draws
     * it lit (base * (ambient + light * max(N.L, 0) * visibility), with the
     * light's cubemap shadows and its shadow map as last rendered), so a
     * reflection of the probe shows the lit scene, sun patches included.
     * {0} = unlit, the base colour as it is: what a shadow probe needs,
     * its alpha being the scene's transparency whatever the light. */
    lc_light light;
    float ambient[3]; /* with a light: ambient light, linear RGB >= 0, finite */
    uint32_t shadows; /* with a light: lc_shadow_flags, as lc_draw_desc.shadows */
} lc_bake_item;

/* How lc_cubemap_bake works (lc_bake_desc.flags). */
typedef enum lc_bake_flags {
    /* The faces are rendered straight into level 0 of the cubemap's texture
     * and its mips built there (LC_MIPS_GENERATE by glGenerateMipmap,
     * LC_MIPS_FILTERED by a shader of the CPU filter's lobe), with
     * no read-back, no CPU copy and no wait on the GPU: the cubemap is then
     * as one made with LC_CUBEMAP_NO_CPU_COPY (its saves are
     * LC_ERROR_UNSUPPORTED; after a context loss it is baked again, or
     * re-supplied). An RGBA16F bake is RGBA8, with a warning, where
     * half floats are not colour-renderable (no EXT_color_buffer_half_float).
     * Without it the faces are read back and the mips built on the CPU. */
    LC_BAKE_ON_GPU = 1u << 0,
    /* With LC_BAKE_ON_GPU: every level is read back once the chain is
     * built, into a CPU copy, so the cubemap can be saved and survives a
     * context loss like any other. */
    LC_BAKE_KEEP_CPU_COPY = 1u << 1,
    /* With LC_BAKE_ON_GPU (and not LC_BAKE_KEEP_CPU_COPY): nothing is drawn
     * now. The cubemap is registered with no texture yet and its first bake
     * begun, as lc_cubemap_update_begin(desc) begins one, to be carried out
     * by lc_cubemap_update_step within the host's budget: a probe baked
     * without the frame that bakes it all at once. Until that update
     * completes the cubemap is pending, and what reads it leaves it out,
     * never black: a draw whose environment probe reads it draws without
     * the environment term (or, blending, with the others and the
     * fallback), a light whose shadow probe reads it casts no cubemap
     * shadows (lc_light_get_shader_params gives weight 0), and
     * lc_blend_get_shader_params leaves its probe out of the slots. */
    LC_BAKE_DEFERRED = 1u << 2,
    LC_BAKE_FLAGS_FORCE_32BIT = 0x7FFFFFFF
} lc_bake_flags;

typedef struct lc_bake_desc {
    float position[3];         /* the capture point, world space */
    uint32_t size;             /* face size in pixels; 0 = 256 */
    lc_pixel_format format;    /* 0 = RGBA8; or LC_FORMAT_RGBA16F */
    lc_mip_mode mips;          /* 0 = LC_MIPS_NONE; GENERATE or FILTERED */
    const lc_bake_item* items; /* the module draws these, in order ... */
    uint32_t item_count;
    lc_bake_face_fn draw_face; /* ... and then calls this, if set (both may be used) */
    void* draw_user;
    float background[3];     /* colour where nothing is drawn (alpha there is 0), finite */
    float near_plane;        /* > 0; 0 = 0.01 */
    float far_plane;         /* finite, > near_plane (after its default); 0 = 1000 */
    lc_progress_fn progress; /* 0 = none; stages "bake faces", then mips */
    void* progress_user;
    const char* label; /* 0 = "baked cubemap" */
    uint32_t flags;    /* (0.4.0) lc_bake_flags; 0 = read back, mips on the CPU */
} lc_bake_desc;

/* Renders the scene into a new cubemap from `position`: colour in rgb,
 * transparency in alpha (opaque 1, 1 - transparency for see-through
 * surfaces, background and openings 0), then builds the mip chain. The faces
 * are read back into the module's CPU copy, so a baked cubemap survives a
 * context loss like any other (lc_context_restored re-uploads it; nothing
 * is re-baked) and can be saved; with LC_BAKE_ON_GPU nothing is read back
 * and the chain is built on the GPU (see lc_bake_flags). To use it, point a probe at it
 * (lc_probe_create or lc_probe_update). Every item is checked before
 * anything is drawn; a bad one fails the bake with one log line that names
 * it. Errors: LC_ERROR_INVALID_ARGUMENT (NaN position or background, size
 * over LC_MAX_IMAGE_SIZE, planes out of order, nothing to draw, a bad item
 * value, flags outside lc_bake_flags, LC_BAKE_KEEP_CPU_COPY or
 * LC_BAKE_DEFERRED without LC_BAKE_ON_GPU, both of them), an item's LC_ERROR_INVALID_HANDLE (mesh, base
 * texture or light), LC_ERROR_UNSUPPORTED (on the CPU path, RGBA16F without a
 * renderable half-float format), LC_ERROR_OUT_OF_MEMORY (the read-back
 * buffers or the CPU copy, allocated before any face is drawn, the mip
 * chain, or GL's memory for the texture), LC_ERROR_SHADER, LC_ERROR_CONTEXT_LOST. GL
 * state touched: every group of the list (restored). */
LC_API lc_result lc_cubemap_bake(lc_context* ctx, const lc_bake_desc* desc, lc_cubemap* out);

/* ------------------------------------------------------------------------ */
/* Probes updated at runtime                                                */
/* ------------------------------------------------------------------------ */
/* A cubemap baked with LC_BAKE_ON_GPU (and no CPU copy) is re-baked in
 * steps, a few faces a frame, double-buffered: the steps draw into a second
 * texture, and draws go on reading the last complete one until the new one
 * is finished (faces and mips), which then takes its place at once. No
 * step reads anything back or waits on the GPU. */

/* How much one lc_cubemap_update_step does. */
typedef struct lc_update_budget {
    uint32_t faces; /* faces rendered per step; 0 = 1 (a full update takes 6 steps) */
    /* LC_MIPS_FILTERED: texels of the chain filtered per step once the
     * faces are done, a face of a level at a time, level by level (at
     * least one face a step, so a face of level 1, (size/2)^2 texels, is
     * the smallest useful budget: the chain's costliest part); 0 = the
     * whole chain in the step that renders the last face. A box chain
     * (LC_MIPS_GENERATE) is always built whole. */
    uint32_t mip_texels;
} lc_update_budget;

/* Starts (or restarts, dropping its progress) a re-bake of `cubemap` from
 * `desc`: a new position, items or callback, the same size, format (as
 * baked: RGBA8 where RGBA16F fell back), mip mode and flags LC_BAKE_ON_GPU.
 * The items are copied; the meshes, textures and lights they name, the
 * draw_face callback and its user pointer must stay valid until the update
 * completes. A lit item is lit as its light is at each step (a light moved
 * mid-update lights the faces of one update from different places; the
 * next update catches up). desc.label and desc.progress are not used. No GL call.
 * Errors: LC_ERROR_INVALID_HANDLE, LC_ERROR_INVALID_ARGUMENT (as
 * lc_cubemap_bake's, a cubemap not baked with LC_BAKE_ON_GPU or keeping a
 * CPU copy, or another size, format or mip mode), LC_ERROR_OUT_OF_MEMORY. */
LC_API lc_result lc_cubemap_update_begin(lc_context* ctx, lc_cubemap cubemap, const lc_bake_desc* desc);

/* One step of the update begun: the next budget->faces faces, then (in the
 * same step as the last face, and in the steps after it) the mips, as
 * budget->mip_texels says; the step that finishes the chain puts the new
 * cubemap in place and sets *complete to 1 (else 0). The first step of a cubemap's
 * first update makes its second texture. Errors: LC_ERROR_INVALID_HANDLE
 * (also an item's mesh, texture or light destroyed since begin; the update stays),
 * LC_ERROR_INVALID_ARGUMENT (NULL budget or complete, no update begun),
 * LC_ERROR_OUT_OF_MEMORY (GL's, for the second texture), LC_ERROR_SHADER,
 * LC_ERROR_CONTEXT_LOST (the update is dropped with the context). GL state
 * touched: every group of the list (restored). */
LC_API lc_result lc_cubemap_update_step(lc_context* ctx, lc_cubemap cubemap, const lc_update_budget* budget,
                                        int* complete);

#ifdef __cplusplus
}
#endif

#endif /* LOCALCUBE_H */
