/*
 * chess_viewer — the chess room in a window (SDL2), interactive.
 *
 * The same scene and the same frame function as chess_room; only the
 * window, the input and the title bar are its own. Arrow keys or WASD move
 * the light, a mouse drag on the floor moves the pawn, 1-8 toggle the
 * effects, space pauses the animation, Esc or Q quits.
 *
 *   chess_viewer [--size WxH] [--frames N] [--screenshot FILE] [--cubemap N]
 *                [--quality low|medium|high] [--effects LIST]
 *                [--probe-budget FACES] [--no-realtime-probe]
 *
 * With --frames N it renders N frames of the animation and exits: with
 * --screenshot, a test's way to see that a real window drew the room.
 */
#include <SDL.h>
#include <stdio.h>
#include <string.h>

#include "image.h"
#include "localcube/localcube.h"
#include "options.h"
#include "render.h"
#include "scene.h"

#define GL_RENDERER 0x1F01u
#define GL_VERSION 0x1F02u

/* How long one sweep of the light takes, when animating. */
static const double animation_seconds = 12.0;
/* How fast the keys move the light: radians and metres a second. */
static const float turn_speed = 0.8f, climb_speed = 2.0f;

static void print_log(lc_log_level level, const char* message, void* user) {
    (void)user;
    if (level != LC_LOG_INFO) fprintf(stderr, "localcube: %s\n", message);
}

/* SDL's loader in the module's shape. A data pointer becomes a function
 * pointer through memcpy, which ISO C allows where a cast is not. */
static lc_gl_proc get_proc_address(void* user, const char* name) {
    (void)user;
    void* p = SDL_GL_GetProcAddress(name);
    lc_gl_proc f;
    memcpy(&f, &p, sizeof f);
    return f;
}

/* A window with a GL ES 3.0 context, or else desktop GL 3.3 core (the
 * module takes it with GL_ARB_ES3_compatibility). */
static SDL_Window* open_window(const cr_options* o, SDL_GLContext* context) {
    static const struct {
        int profile, major, minor;
        const char* name;
    } tries[] = {
        {SDL_GL_CONTEXT_PROFILE_ES, 3, 0, "OpenGL ES 3.0"},
        {SDL_GL_CONTEXT_PROFILE_CORE, 3, 3, "OpenGL 3.3 core"},
    };
    for (int i = 0; i < 2; ++i) {
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, tries[i].profile);
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, tries[i].major);
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, tries[i].minor);
        SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 24);
        SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
        SDL_Window* window = SDL_CreateWindow("chess room", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                                              (int)o->width, (int)o->height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE);
        if (!window) {
            fprintf(stderr, "chess_viewer: no window: %s\n", SDL_GetError());
            return NULL;
        }
        *context = SDL_GL_CreateContext(window);
        if (*context) return window;
        fprintf(stderr, "chess_viewer: no %s context: %s\n", tries[i].name, SDL_GetError());
        SDL_DestroyWindow(window);
    }
    return NULL;
}

/* The title bar: frame time and which effects are on. */
static void show_title(SDL_Window* window, double frame_ms, uint32_t effects, int animating) {
    char title[256];
    int n = snprintf(title, sizeof title, "chess room  %.1f ms  |", frame_ms);
    for (uint32_t i = 0; i < CR_EFFECT_COUNT && n > 0 && (size_t)n < sizeof title; ++i)
        n += snprintf(title + n, sizeof title - (size_t)n, " %u:%s%s", i + 1, effects & (1u << i) ? "" : "no-",
                      cr_effect_name(i));
    if (n > 0 && (size_t)n < sizeof title)
        snprintf(title + n, sizeof title - (size_t)n, " | space: %s", animating ? "pause" : "animate");
    SDL_SetWindowTitle(window, title);
}

/* Moves the pawn to the floor point under the mouse. */
static void drag_pawn(SDL_Window* window, cr_state* state, int mouse_x, int mouse_y) {
    int ww, wh, dw, dh;
    SDL_GetWindowSize(window, &ww, &wh);
    SDL_GL_GetDrawableSize(window, &dw, &dh);
    const float x = (float)mouse_x * (float)dw / (float)ww, y = (float)mouse_y * (float)dh / (float)wh;
    if (cr_render_floor_point((uint32_t)dw, (uint32_t)dh, x, y, state->pawn)) cr_state_clamp(state);
}

/* The interactive loop (or N frames of the animation), leaving in `state`
 * what it drew last, for the screenshot. Returns 0 if a frame failed. */
static int run(SDL_Window* window, cr_renderer* renderer, const cr_options* o, cr_state* state) {
    int running = 1, animating = 1, dragging = 0;
    double t = 0.0, title_ms = 0.0;
    uint32_t title_frames = 0, frame = 0;
    Uint64 last = SDL_GetPerformanceCounter(), title_at = last;
    const double ticks = (double)SDL_GetPerformanceFrequency();
    while (running && (o->frames == 0 || frame < o->frames)) {
        SDL_Event e;
        while (SDL_PollEvent(&e)) {
            if (e.type == SDL_QUIT) running = 0;
            if (e.type == SDL_KEYDOWN) {
                const SDL_Keycode k = e.key.keysym.sym;
                if (k == SDLK_ESCAPE || k == SDLK_q) running = 0;
                if (k == SDLK_SPACE) animating = !animating;
                if (k >= SDLK_1 && k < SDLK_1 + CR_EFFECT_COUNT) state->effects ^= 1u << (k - SDLK_1);
            }
            if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT) {
                dragging = 1;
                animating = 0;
                drag_pawn(window, state, e.button.x, e.button.y);
            }
            if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_LEFT) dragging = 0;
            if (e.type == SDL_MOUSEMOTION && dragging) drag_pawn(window, state, e.motion.x, e.motion.y);
        }
        const Uint64 now = SDL_GetPerformanceCounter();
        const float dt = (float)((double)(now - last) / ticks);
        last = now;

        /* Held keys move the light smoothly, and stop the animation. */
        const Uint8* keys = SDL_GetKeyboardState(NULL);
        const float turn = (float)(keys[SDL_SCANCODE_RIGHT] || keys[SDL_SCANCODE_D]) -
                           (float)(keys[SDL_SCANCODE_LEFT] || keys[SDL_SCANCODE_A]);
        const float climb = (float)(keys[SDL_SCANCODE_UP] || keys[SDL_SCANCODE_W]) -
                            (float)(keys[SDL_SCANCODE_DOWN] || keys[SDL_SCANCODE_S]);
        if (turn != 0.0f || climb != 0.0f) {
            animating = 0;
            state->light_angle += turn * turn_speed * dt;
            state->light_height += climb * climb_speed * dt;
            cr_state_clamp(state);
        }
        if (o->frames) { /* a fixed run: the same frames as chess_room's */
            cr_state_animate(state, (float)frame / (float)o->frames);
        } else if (animating) {
            t += dt / animation_seconds;
            t -= (double)(int)t;
            cr_state_animate(state, (float)t);
        }

        int w, h;
        SDL_GL_GetDrawableSize(window, &w, &h);
        const Uint64 t0 = SDL_GetPerformanceCounter();
        if (cr_render_frame(renderer, state, (uint32_t)w, (uint32_t)h) != LC_OK) return 0;
        cr_render_finish(renderer);
        title_ms += 1e3 * (double)(SDL_GetPerformanceCounter() - t0) / ticks;
        ++title_frames;
        ++frame;
        if ((double)(now - title_at) / ticks > 0.5) {
            show_title(window, title_ms / title_frames, state->effects, animating);
            title_ms = 0.0;
            title_frames = 0;
            title_at = now;
        }
        SDL_GL_SwapWindow(window);
    }
    return 1;
}

/* The state drawn once more into the back buffer, read back, written. */
static int screenshot(SDL_Window* window, cr_renderer* renderer, const cr_state* state, const char* path) {
    int w, h;
    SDL_GL_GetDrawableSize(window, &w, &h);
    cr_image image;
    if (!cr_image_create(&image, (uint32_t)w, (uint32_t)h, 0, 0, 0)) return 0;
    int ok = cr_render_frame(renderer, state, image.width, image.height) == LC_OK;
    if (ok) {
        cr_render_read(renderer, image.width, image.height, image.pixels);
        const char* slash = strrchr(path, '/');
        char folder[1024];
        if (slash && (size_t)(slash - path) < sizeof folder) {
            memcpy(folder, path, (size_t)(slash - path));
            folder[slash - path] = '\0';
            ok = cr_make_directories(folder);
        }
        ok = ok && cr_image_write(&image, path);
    }
    cr_image_destroy(&image);
    if (ok) printf("wrote %s (%dx%d)\n", path, w, h);
    return ok;
}

int main(int argc, char** argv) {
    cr_options o;
    const int parsed = cr_options_parse(CR_PROGRAM_VIEWER, argc, argv, &o);
    if (parsed) return parsed == 1 ? 0 : 2;
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
        fprintf(stderr, "chess_viewer: SDL_Init: %s\n", SDL_GetError());
        return 1;
    }
    SDL_GLContext gl = NULL;
    SDL_Window* window = open_window(&o, &gl);
    if (!window) {
        SDL_Quit();
        return 1;
    }
    SDL_GL_SetSwapInterval(o.frames ? 0 : 1); /* a fixed run goes as fast as it can */
    const unsigned char* (*get_string)(uint32_t) =
        (const unsigned char* (*)(uint32_t))get_proc_address(NULL, "glGetString");
    printf("chess viewer: %s video, %s (%s)\n", SDL_GetCurrentVideoDriver(),
           get_string ? (const char*)get_string(GL_RENDERER) : "?",
           get_string ? (const char*)get_string(GL_VERSION) : "?");

    lc_context_desc cd = {0};
    cd.get_proc_address = get_proc_address;
    cd.log = print_log;
    lc_context* ctx = NULL;
    lc_result r = lc_context_create(&cd, &ctx);
    int status = 1;
    cr_scene scene;
    cr_renderer renderer;
    cr_scene_settings settings;
    cr_options_scene_settings(&o, &settings);
    if (r != LC_OK) {
        fprintf(stderr, "chess_viewer: lc_context_create: %s\n", lc_result_string(r));
    } else if (cr_scene_create(ctx, &settings, &scene) == LC_OK) {
        printf("  probes baked in %.3f s (room) + %.3f s (alcove)\n", scene.bake_seconds, scene.alcove_bake_seconds);
        cr_state state;
        cr_state_animate(&state, 0.0f);
        state.effects = o.effects;
        if (cr_renderer_init(&renderer, &scene, get_proc_address, NULL) && run(window, &renderer, &o, &state) &&
            (!o.screenshot || screenshot(window, &renderer, &state, o.screenshot)))
            status = 0;
        cr_scene_destroy(&scene);
    }
    lc_context_destroy(ctx);
    SDL_GL_DeleteContext(gl);
    SDL_DestroyWindow(window);
    SDL_Quit();
    return status;
}
