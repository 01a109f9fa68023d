/*
 * localcube/platform.h — offscreen OpenGL ES 3 contexts for tests, tools and
 * CI jobs of hosts.
 *
 * The module (localcube.h) never creates a context: it draws on whatever
 * context the host made current. This small companion library makes one when
 * there is no window: through EGL surfaceless (Mesa), EGL device (a GPU with
 * no display) or OSMesa (a desktop core-profile context that runs the same
 * `#version 300 es` shaders). Backend libraries are opened at run time, so a
 * missing one is an error message, not a link failure.
 *
 * Every platform owns an offscreen framebuffer of the requested size (colour
 * plus 24-bit depth) that is bound as the draw and read framebuffer after
 * creation and after lc_platform_make_current().
 *
 * C99. Not used by the module itself; an Android build does not need it.
 */
#ifndef LOCALCUBE_PLATFORM_H
#define LOCALCUBE_PLATFORM_H

#include <stddef.h>
#include <stdint.h>

#include "localcube/localcube.h" /* lc_gl_proc */

#ifdef __cplusplus
extern "C" {
#endif

/* Which offscreen backend to start. */
typedef enum lc_platform_backend {
    /* Zero: the LC_PLATFORM environment variable if set, else the first of
     * egl-device (hardware devices only), egl-surfaceless, osmesa that starts. */
    LC_PLATFORM_AUTO = 0,
    LC_PLATFORM_EGL_SURFACELESS, /* EGL_MESA_platform_surfaceless */
    LC_PLATFORM_EGL_DEVICE,      /* EGL_EXT_platform_device; any device, software included */
    LC_PLATFORM_OSMESA,          /* OSMesa core profile >= 3.3, GL_ARB_ES3_compatibility */
    LC_PLATFORM_BACKEND_COUNT,
    LC_PLATFORM_BACKEND_FORCE_32BIT = 0x7FFFFFFF
} lc_platform_backend;

/* Pixel format of the offscreen colour buffer. */
typedef enum lc_platform_color_format {
    LC_PLATFORM_COLOR_RGBA8 = 0, /* zero: 8-bit normalized */
    LC_PLATFORM_COLOR_RGBA32F,   /* needs EXT_color_buffer_float on ES */
    LC_PLATFORM_COLOR_FORCE_32BIT = 0x7FFFFFFF
} lc_platform_color_format;

typedef struct lc_platform_desc {
    lc_platform_backend backend;           /* 0 = LC_PLATFORM_AUTO */
    uint32_t width;                        /* 0 = 256 */
    uint32_t height;                       /* 0 = 256 */
    lc_platform_color_format color_format; /* 0 = RGBA8 */
} lc_platform_desc;

typedef struct lc_platform lc_platform;

/* Starts a backend, makes its context current on the calling thread and
 * binds the offscreen framebuffer. Returns NULL on failure and writes a
 * one-line reason naming the backend into `error` (may be NULL). */
lc_platform* lc_platform_create(const lc_platform_desc* desc, char* error, size_t error_size);

/* Destroys the context and everything in it. NULL is ignored. */
void lc_platform_destroy(lc_platform* platform);

/* Makes the context current again and binds the offscreen framebuffer.
 * Returns 1 on success, 0 on failure. */
int lc_platform_make_current(lc_platform* platform);

/* The backend actually started (never LC_PLATFORM_AUTO). */
lc_platform_backend lc_platform_get_backend(const lc_platform* platform);

/* "egl-surfaceless", "egl-device", "osmesa" or "auto"; the names LC_PLATFORM accepts. */
const char* lc_platform_backend_name(lc_platform_backend backend);

/* Parses a backend name as above. Returns 1 and writes `out` on success, 0 on an unknown name. */
int lc_platform_backend_from_name(const char* name, lc_platform_backend* out);

/* The GL_RENDERER and GL_VERSION strings of the context, e.g. for logs. */
const char* lc_platform_renderer(const lc_platform* platform);
const char* lc_platform_gl_version(const lc_platform* platform);

/* The offscreen framebuffer object and its size. */
uint32_t lc_platform_framebuffer(const lc_platform* platform);
uint32_t lc_platform_width(const lc_platform* platform);
uint32_t lc_platform_height(const lc_platform* platform);

/* Clears the offscreen framebuffer's colour to (r, g, b, a) and depth to 1. */
void lc_platform_clear(lc_platform* platform, float r, float g, float b, float a);

/* GL entry point lookup for this platform's context, with the signature
 * lc_context_desc.get_proc_address expects; pass the platform as `user`. */
lc_gl_proc lc_platform_get_proc_address(void* user, const char* name);

/* Reads the whole offscreen colour buffer, top row first (image order, not
 * GL order). `rgba8` holds width*height*4 bytes; `rgba32f` width*height*4
 * floats and needs LC_PLATFORM_COLOR_RGBA32F. Finishes rendering first.
 * Return 1 on success, 0 on failure (wrong colour format, GL error). */
int lc_platform_read_rgba8(lc_platform* platform, uint8_t* rgba8);
int lc_platform_read_rgba32f(lc_platform* platform, float* rgba32f);

/* Writes tightly packed RGBA8 pixels (top row first) as a PNG file.
 * Returns 1 on success, 0 on failure. */
int lc_platform_write_png(const char* path, uint32_t width, uint32_t height, const uint8_t* rgba8);

#ifdef __cplusplus
}
#endif

#endif /* LOCALCUBE_PLATFORM_H */
