/* Compiled as strict C99 with every warning an error: the public header must
 * be plain C, and the library must link and answer from a C program. */
#include <stdio.h>
#include <string.h>

#include "localcube/localcube.h"

static lc_gl_proc no_gl(void* user, const char* name) {
    (void)user;
    (void)name;
    return NULL;
}

int main(void) {
    lc_context_desc desc = {0};
    lc_context* ctx = NULL;
    lc_mesh mesh = {0};
    lc_mesh_desc mesh_desc = {0};
    const uint8_t indices[3] = {0, 1, 2};
    lc_cubemap_desc cubemap_desc = {0};
    lc_draw_desc draw = {0};
    int failures = 0;

    if (lc_api_version() != LC_API_VERSION) {
        puts("version mismatch");
        ++failures;
    }
    if (strcmp(lc_result_string(LC_ERROR_INVALID_HANDLE), "LC_ERROR_INVALID_HANDLE") != 0) ++failures;
    desc.get_proc_address = no_gl;
    if (lc_context_create(&desc, &ctx) != LC_ERROR_UNSUPPORTED || ctx != NULL) {
        puts("create");
        ++failures;
    }
    if (lc_mesh_destroy(NULL, mesh) != LC_ERROR_INVALID_ARGUMENT) ++failures;
    /* The 0.4.0 fields: 8-bit indices and an interleaved layout. */
    mesh_desc.index_data = indices;
    mesh_desc.index_type = LC_INDEX_UINT8;
    mesh_desc.index_count = 3;
    mesh_desc.layout.position.stride = mesh_desc.layout.normal.stride = 24;
    mesh_desc.layout.normal.offset = 12;
    if (lc_mesh_create(NULL, &mesh_desc, &mesh) != LC_ERROR_INVALID_ARGUMENT) ++failures;
    (void)cubemap_desc;
    if (lc_draw(NULL, &draw) != LC_ERROR_INVALID_ARGUMENT) ++failures;
    lc_context_destroy(NULL);
    printf("c99 consumer: %s\n", failures ? "FAILED" : "ok");
    return failures ? 1 : 0;
}
