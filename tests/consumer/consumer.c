/*
 * A host's smallest use of an installed localcube, in C only: an offscreen
 * context from the platform library, a mesh, a cubemap, a probe, one lc_draw,
 * then the pixels checked and everything destroyed. Prints OK on success.
 * Built by tests/consumer/run.sh through find_package, pkg-config and
 * add_subdirectory.
 */
#include <stdio.h>
#include <stdlib.h>

#include <localcube/localcube.h>
#include <localcube/platform.h>

#define SIZE 64
#define FACE 4

static int fail(const char* what, lc_result r) {
    fprintf(stderr, "consumer: %s: %s\n", what, lc_result_string(r));
    return 1;
}

/* A mirror quad over the middle of the view reflects a cubemap of one colour
 * everywhere: inside it that colour, around it the clear colour. */
static int draw_and_check(lc_context* ctx, lc_platform* platform) {
    const float positions[12] = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};
    const float normals[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const uint32_t indices[6] = {0, 1, 2, 0, 2, 3};
    lc_mesh_desc mesh_desc = {0};
    mesh_desc.positions = positions;
    mesh_desc.normals = normals;
    mesh_desc.vertex_count = 4;
    mesh_desc.indices = indices;
    mesh_desc.index_count = 6;
    lc_mesh mesh;
    lc_result r = lc_mesh_create(ctx, &mesh_desc, &mesh);
    if (r != LC_OK) return fail("lc_mesh_create", r);

    static uint8_t pixels[FACE * FACE * 4];
    for (int i = 0; i < FACE * FACE; ++i) {
        pixels[4 * i] = 40;
        pixels[4 * i + 1] = 200;
        pixels[4 * i + 2] = 90;
        pixels[4 * i + 3] = 255;
    }
    lc_cubemap_desc cubemap_desc = {0};
    for (int f = 0; f < 6; ++f) {
        cubemap_desc.faces[f].width = cubemap_desc.faces[f].height = FACE;
        cubemap_desc.faces[f].pixels = pixels;
    }
    lc_cubemap cubemap;
    if ((r = lc_cubemap_create(ctx, &cubemap_desc, &cubemap)) != LC_OK) return fail("lc_cubemap_create", r);

    lc_probe_desc probe_desc = {0};
    probe_desc.cubemap = cubemap;
    probe_desc.proxy = LC_PROXY_BOX;
    for (int i = 0; i < 3; ++i) {
        probe_desc.box_min[i] = -2.0f;
        probe_desc.box_max[i] = 2.0f;
    }
    lc_probe probe;
    if ((r = lc_probe_create(ctx, &probe_desc, &probe)) != LC_OK) return fail("lc_probe_create", r);

    lc_draw_desc draw = {0};
    draw.mesh = mesh;
    draw.material.environment = probe;
    draw.material.reflectivity = 1.0f;
    for (int i = 0; i < 4; ++i) draw.view_projection[i * 5] = 1.0f; /* clip space = world space */
    draw.camera_position[2] = 1.5f;
    lc_platform_clear(platform, 0.0f, 0.0f, 0.0f, 1.0f);
    if ((r = lc_draw(ctx, &draw)) != LC_OK) return fail("lc_draw", r);

    static uint8_t image[SIZE * SIZE * 4];
    if (!lc_platform_read_rgba8(platform, image)) return fail("lc_platform_read_rgba8", LC_OK);
    const uint8_t* centre = image + 4 * (SIZE / 2 * SIZE + SIZE / 2);
    const uint8_t* corner = image;
    if (abs(centre[0] - 40) > 3 || abs(centre[1] - 200) > 3 || abs(centre[2] - 90) > 3 || corner[1] > 3) {
        fprintf(stderr, "consumer: centre %d %d %d (want 40 200 90), corner green %d (want 0)\n", centre[0], centre[1],
                centre[2], corner[1]);
        return 1;
    }
    if ((r = lc_probe_destroy(ctx, probe)) != LC_OK) return fail("lc_probe_destroy", r);
    if ((r = lc_cubemap_destroy(ctx, cubemap)) != LC_OK) return fail("lc_cubemap_destroy", r);
    if ((r = lc_mesh_destroy(ctx, mesh)) != LC_OK) return fail("lc_mesh_destroy", r);
    return 0;
}

int main(void) {
    lc_platform_desc platform_desc = {0};
    platform_desc.width = platform_desc.height = SIZE;
    char error[256];
    lc_platform* platform = lc_platform_create(&platform_desc, error, sizeof error);
    if (!platform) {
        fprintf(stderr, "consumer: %s\n", error);
        return 1;
    }
    lc_context_desc desc = {0};
    desc.get_proc_address = lc_platform_get_proc_address;
    desc.loader_user = platform;
    lc_context* ctx = NULL;
    lc_result r = lc_context_create(&desc, &ctx);
    int status = r == LC_OK ? draw_and_check(ctx, platform) : fail("lc_context_create", r);
    const char* backend = lc_platform_backend_name(lc_platform_get_backend(platform));
    lc_context_destroy(ctx);
    lc_platform_destroy(platform);
    const uint32_t v = lc_api_version();
    if (status == 0 && v != LC_API_VERSION) status = fail("lc_api_version: not the header's", LC_OK);
    if (status == 0) printf("OK (%s, localcube %u.%u.%u)\n", backend, v >> 22, (v >> 12) & 0x3ffu, v & 0xfffu);
    return status;
}
