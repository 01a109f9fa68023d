/*
 * host_renderer.c — the host's own renderer (host_renderer.h).
 */
#include "host_renderer.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char* hs_gl_load(hs_gl* gl, lc_get_proc_address_fn get_proc_address, void* user) {
#define HS_GL_LOAD(type, name)                                           \
    gl->name = (type)(void (*)(void))get_proc_address(user, "gl" #name); \
    if (!gl->name) return "gl" #name;
    HS_GL_FUNCTIONS(HS_GL_LOAD)
#undef HS_GL_LOAD
    return NULL;
}

/* The whole of a text file, NUL-terminated (free it), or NULL. */
static char* read_text(const char* dir, const char* name) {
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE* f = fopen(path, "rb");
    if (!f) return NULL;
    char* text = NULL;
    if (fseek(f, 0, SEEK_END) == 0) {
        const long size = ftell(f);
        if (size >= 0 && fseek(f, 0, SEEK_SET) == 0 && (text = malloc((size_t)size + 1))) {
            if (fread(text, 1, (size_t)size, f) != (size_t)size) {
                free(text);
                text = NULL;
            } else {
                text[size] = '\0';
            }
        }
    }
    fclose(f);
    return text;
}

/* One stage: the version and precision (the host's to choose), the module's
 * library, then the host's file. */
static GLuint compile(hs_renderer* r, GLenum type, const char* dir, const char* name, char* error, size_t error_size) {
    char* body = read_text(dir, name);
    if (!body) {
        snprintf(error, error_size, "cannot read %s/%s", dir, name);
        return 0;
    }
    const char* parts[3] = {"#version 300 es\nprecision highp float;\n", lc_shader_library_source(), body};
    const GLuint shader = r->gl.CreateShader(type);
    r->gl.ShaderSource(shader, 3, parts, NULL);
    r->gl.CompileShader(shader);
    free(body);
    GLint ok = 0;
    r->gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = "";
        r->gl.GetShaderInfoLog(shader, sizeof log, NULL, log);
        snprintf(error, error_size, "%s: %s", name, log);
        r->gl.DeleteShader(shader);
        return 0;
    }
    return shader;
}

int hs_renderer_init(hs_renderer* r, lc_get_proc_address_fn get_proc_address, void* user, const char* shader_dir,
                     char* error, size_t error_size) {
    memset(r, 0, sizeof *r);
    const char* missing = hs_gl_load(&r->gl, get_proc_address, user);
    if (missing) {
        snprintf(error, error_size, "the GL context lacks %s", missing);
        return 1;
    }
    const hs_gl* gl = &r->gl;
    const GLuint vertex = compile(r, GL_VERTEX_SHADER, shader_dir, "host_surface.vert", error, error_size);
    const GLuint fragment =
        vertex ? compile(r, GL_FRAGMENT_SHADER, shader_dir, "host_surface.frag", error, error_size) : 0;
    if (!fragment) {
        if (vertex) gl->DeleteShader(vertex);
        return 1;
    }
    r->program = gl->CreateProgram();
    gl->AttachShader(r->program, vertex);
    gl->AttachShader(r->program, fragment);
    gl->LinkProgram(r->program);
    gl->DeleteShader(vertex);
    gl->DeleteShader(fragment);
    GLint linked = 0;
    gl->GetProgramiv(r->program, GL_LINK_STATUS, &linked);
    if (!linked) {
        char log[1024] = "";
        gl->GetProgramInfoLog(r->program, sizeof log, NULL, log);
        snprintf(error, error_size, "linking the host's program: %s", log);
        hs_renderer_destroy(r);
        return 1;
    }
    gl->UniformBlockBinding(r->program, gl->GetUniformBlockIndex(r->program, "HostFrame"), 0);
    gl->UniformBlockBinding(r->program, gl->GetUniformBlockIndex(r->program, "HostProbe"), 1);
    gl->UniformBlockBinding(r->program, gl->GetUniformBlockIndex(r->program, "HostLight"), 2);
#define HS_UNIFORM(member, name) r->member = gl->GetUniformLocation(r->program, name);
    HS_UNIFORM(u_model, "u_model")
    HS_UNIFORM(u_albedo, "u_albedo")
    HS_UNIFORM(u_probe, "u_probe")
    HS_UNIFORM(u_shadow_cubemap, "u_shadow_cubemap")
    HS_UNIFORM(u_shadowed, "u_shadowed")
    HS_UNIFORM(u_albedo_color, "u_albedo_color")
    HS_UNIFORM(u_look, "u_look")
    HS_UNIFORM(u_reflectivity, "u_reflectivity")
    HS_UNIFORM(u_ior, "u_ior")
    HS_UNIFORM(u_corrected, "u_corrected")
#undef HS_UNIFORM
    gl->GenBuffers(1, &r->frame_block);
    gl->GenBuffers(1, &r->probe_block);
    gl->GenBuffers(1, &r->light_block);
    static const uint8_t white[4] = {255, 255, 255, 255};
    gl->GenTextures(1, &r->white);
    gl->BindTexture(GL_TEXTURE_2D, r->white);
    gl->TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl->TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl->BindTexture(GL_TEXTURE_2D, 0);
    if (gl->GetError() != GL_NO_ERROR) {
        snprintf(error, error_size, "a GL error while making the host's blocks");
        hs_renderer_destroy(r);
        return 1;
    }
    return 0;
}

void hs_renderer_destroy(hs_renderer* r) {
    if (!r->gl.DeleteProgram) return; /* never loaded */
    r->gl.DeleteProgram(r->program);
    r->gl.DeleteBuffers(1, &r->frame_block);
    r->gl.DeleteBuffers(1, &r->probe_block);
    r->gl.DeleteBuffers(1, &r->light_block);
    r->gl.DeleteTextures(1, &r->white);
    memset(r, 0, sizeof *r);
}

int hs_mesh_create(hs_renderer* r, const hs_mesh_data* data, hs_mesh* out) {
    const hs_gl* gl = &r->gl;
    enum { kFloats = 8 }; /* position, normal, uv */
    float* vertices = malloc((size_t)data->vertex_count * kFloats * sizeof(float));
    if (!vertices) return 1;
    for (uint32_t i = 0; i < data->vertex_count; ++i) {
        float* v = vertices + (size_t)i * kFloats;
        memcpy(v, data->positions + 3 * i, 3 * sizeof(float));
        memcpy(v + 3, data->normals + 3 * i, 3 * sizeof(float));
        v[6] = data->uvs ? data->uvs[2 * i] : 0.0f;
        v[7] = data->uvs ? data->uvs[2 * i + 1] : 0.0f;
    }
    memset(out, 0, sizeof *out);
    gl->GenVertexArrays(1, &out->vertex_array);
    gl->BindVertexArray(out->vertex_array);
    gl->GenBuffers(1, &out->vertices);
    gl->BindBuffer(GL_ARRAY_BUFFER, out->vertices);
    gl->BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)((size_t)data->vertex_count * kFloats * sizeof(float)), vertices,
                   GL_STATIC_DRAW);
    free(vertices);
    const GLsizei stride = kFloats * sizeof(float);
    for (GLuint a = 0; a < 3; ++a) {
        gl->EnableVertexAttribArray(a);
        gl->VertexAttribPointer(a, a == 2 ? 2 : 3, GL_FLOAT, GL_FALSE, stride, (const void*)(a * 3 * sizeof(float)));
    }
    gl->GenBuffers(1, &out->indices);
    gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, out->indices);
    gl->BufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(data->index_count * sizeof(uint32_t)), data->indices,
                   GL_STATIC_DRAW);
    out->index_count = (GLsizei)data->index_count;
    gl->BindVertexArray(0);
    gl->BindBuffer(GL_ARRAY_BUFFER, 0);
    return gl->GetError() == GL_NO_ERROR ? 0 : 1;
}

void hs_mesh_destroy(hs_renderer* r, hs_mesh* mesh) {
    r->gl.DeleteVertexArrays(1, &mesh->vertex_array);
    r->gl.DeleteBuffers(1, &mesh->vertices);
    r->gl.DeleteBuffers(1, &mesh->indices);
    memset(mesh, 0, sizeof *mesh);
}

lc_result hs_draw(hs_renderer* r, lc_context* ctx, const hs_mesh* mesh, const float* model, const hs_material* material,
                  const hs_view* view, lc_probe probe, GLuint probe_cubemap) {
    static const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    if (!model) model = identity;
    /* The module's part: its probe's values for this object and camera. */
    lc_probe_shader_params probe_params;
    lc_light_shader_params light_params;
    memset(&light_params, 0, sizeof light_params);
    lc_result result = lc_probe_get_shader_params(ctx, probe, model, view->eye, &probe_params);
    if (result == LC_OK && view->shadow_light.id)
        result = lc_light_get_shader_params(ctx, view->shadow_light, model, &light_params);
    if (result != LC_OK) return result;

    const hs_gl* gl = &r->gl;
    struct {
        float view_projection[16], eye[4], light[4], light_color[4], ambient[4];
    } frame;
    memcpy(frame.view_projection, view->view_projection, sizeof frame.view_projection);
    memcpy(frame.eye, view->eye, 3 * sizeof(float));
    memcpy(frame.light, view->light, 3 * sizeof(float));
    memcpy(frame.light_color, view->light_color, 3 * sizeof(float));
    memcpy(frame.ambient, view->ambient, 3 * sizeof(float));
    frame.eye[3] = frame.light[3] = frame.light_color[3] = frame.ambient[3] = 1.0f;
    gl->BindBuffer(GL_UNIFORM_BUFFER, r->frame_block);
    gl->BufferData(GL_UNIFORM_BUFFER, sizeof frame, &frame, GL_STREAM_DRAW);
    gl->BindBuffer(GL_UNIFORM_BUFFER, r->probe_block);
    gl->BufferData(GL_UNIFORM_BUFFER, sizeof probe_params, &probe_params, GL_STREAM_DRAW);
    gl->BindBuffer(GL_UNIFORM_BUFFER, r->light_block);
    gl->BufferData(GL_UNIFORM_BUFFER, sizeof light_params, &light_params, GL_STREAM_DRAW);
    gl->BindBuffer(GL_UNIFORM_BUFFER, 0);
    gl->BindBufferBase(GL_UNIFORM_BUFFER, 0, r->frame_block);
    gl->BindBufferBase(GL_UNIFORM_BUFFER, 1, r->probe_block);
    gl->BindBufferBase(GL_UNIFORM_BUFFER, 2, r->light_block);

    gl->UseProgram(r->program);
    gl->UniformMatrix4fv(r->u_model, 1, GL_FALSE, model);
    gl->ActiveTexture(GL_TEXTURE0);
    gl->BindTexture(GL_TEXTURE_2D, material->albedo ? material->albedo : r->white);
    gl->Uniform1i(r->u_albedo, 0);
    gl->ActiveTexture(GL_TEXTURE1);
    gl->BindTexture(GL_TEXTURE_CUBE_MAP, probe_cubemap);
    gl->Uniform1i(r->u_probe, 1);
    gl->ActiveTexture(GL_TEXTURE2);
    gl->BindTexture(GL_TEXTURE_CUBE_MAP, view->shadow_light.id ? view->shadow_cubemap : 0);
    gl->Uniform1i(r->u_shadow_cubemap, 2);
    gl->Uniform1i(r->u_shadowed, view->shadow_light.id ? 1 : 0);
    gl->ActiveTexture(GL_TEXTURE0);
    const float* c = material->albedo_color;
    gl->Uniform3fv(r->u_albedo_color, 1, c);
    gl->Uniform1i(r->u_look, (GLint)material->look);
    gl->Uniform1f(r->u_reflectivity, material->reflectivity);
    gl->Uniform1f(r->u_ior, material->ior > 0.0f ? material->ior : 1.33f);
    gl->Uniform1i(r->u_corrected, material->uncorrected ? 0 : 1);

    gl->BindVertexArray(mesh->vertex_array);
    gl->DrawElements(GL_TRIANGLES, mesh->index_count, GL_UNSIGNED_INT, NULL);
    gl->BindVertexArray(0);
    return LC_OK;
}
