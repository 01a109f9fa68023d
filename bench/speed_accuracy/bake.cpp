// Bake rows: lc_cubemap_bake of the textured room by mip mode,
// lc_cubemap_save_ktx of the filtered chain in each format a probe ships
// in, with the bytes per probe, and the filtered chain built on the GPU
// against the CPU filter.
#include <GLES3/gl3.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/context.h"
#include "groups.h"
#include "image/mips.h"
#include "image/pixel_format.h"
#include "render/gpu_mips.h"

namespace fs = std::filesystem;

namespace lc_bench {

namespace {

// A module step that reports refusal as false: out of memory.
void check_allocated(bool ok, const char* what) { check(ok ? LC_OK : LC_ERROR_OUT_OF_MEMORY, what); }

// LC_MIPS_FILTERED of one RGBA8 level 0 (a gradient: the cost does not
// depend on the texels) on the CPU (generate_filtered_mips, the baseline)
// and on the GPU (build_filtered_mips_on_gpu into the texture's levels,
// as a GPU bake leaves them), timed in one group, each frame bounded by
// glFinish.
void filtered_chain(Bench& bench, uint32_t s, int reps) {
    lc_context* ctx = bench.ctx;
    const lc::detail::GlApi& gl = ctx->gl;
    const auto tex_storage =
        reinterpret_cast<PFNGLTEXSTORAGE2DPROC>(lc_platform_get_proc_address(bench.platform, "glTexStorage2D"));
    const auto tex_sub_image =
        reinterpret_cast<PFNGLTEXSUBIMAGE2DPROC>(lc_platform_get_proc_address(bench.platform, "glTexSubImage2D"));
    if (!tex_storage || !tex_sub_image) {
        std::fprintf(stderr, "speed_accuracy: no glTexStorage2D or glTexSubImage2D\n");
        std::exit(1);
    }
    auto image = std::make_shared<lc::detail::CubemapImage>();
    image->size = s;
    image->format = LC_FORMAT_RGBA8;
    std::vector<uint8_t> texels(4 * size_t(s) * s);
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = uint8_t(i * 7 / 5);
    for (auto& face : image->faces) {
        lc::detail::HostBuffer bytes;
        check_allocated(bytes.assign(lc::detail::default_host_allocator(), texels.data(), texels.size()), "level 0");
        face.push_back(std::move(bytes));
    }
    const uint32_t levels = lc::detail::full_mip_levels(s);
    GLuint texture = 0;
    gl.GenTextures(1, &texture);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, texture);
    tex_storage(GL_TEXTURE_CUBE_MAP, GLsizei(levels), GL_RGBA8, GLsizei(s), GLsizei(s));
    for (int f = 0; f < 6; ++f)
        tex_sub_image(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f), 0, 0, 0, GLsizei(s), GLsizei(s), GL_RGBA,
                      GL_UNSIGNED_BYTE, texels.data());
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, 0);

    const std::string at = "size=" + std::to_string(s);
    std::vector<Config> group(2);
    group[0].effect = group[1].effect = "bake";
    group[0].technique = "generate_filtered_mips";
    group[0].setting = "CPU, RGBA8 " + at;
    group[0].baseline = 0;
    group[0].frame = [image] {
        check_allocated(lc::detail::generate_filtered_mips(image.get(), nullptr, nullptr), "generate_filtered_mips");
    };
    group[1].technique = "build_filtered_mips_on_gpu";
    group[1].setting = "GPU, RGBA8 " + at;
    group[1].baseline = 0;
    group[1].note = "the filtered chain of a texture's level 0 on the GPU, no read-back";
    group[1].frame = [ctx, texture, s, levels] {
        auto saved = ctx->guard("bench", lc::detail::kGpuMipsStateGroups, lc::detail::kGpuMipsTextureUnits,
                                lc_context::kGuardWatchesOutOfMemory);
        check(lc::detail::build_filtered_mips_on_gpu(ctx, texture, s, LC_FORMAT_RGBA8, levels, "bench", "chain"),
              "build_filtered_mips_on_gpu");
    };
    for (Row& row : measure_group("filtered chain " + at, group, reps, 1)) bench.rows.push_back(row);
    gl.DeleteTextures(1, &texture);
}

}  // namespace

void bake(Bench& bench) {
    lc_context* ctx = bench.ctx;
    const lc_test::Room room;
    std::vector<lc_mesh> meshes;
    std::vector<lc_texture> textures;
    std::vector<lc_bake_item> items;
    const std::vector<lc_ref::Mesh> walls = lc_test::room_walls(room);
    for (size_t w = 0; w < walls.size(); ++w) {
        lc_mesh mesh{0};
        check(lc_test::create_module_mesh(ctx, walls[w], &mesh), "wall");
        const lc_ref::Texture tex = lc_test::wall_texture(int(w));
        lc_texture_desc td{};
        td.image = {tex.width, tex.height, tex.rgba8.data()};
        lc_texture texture{0};
        check(lc_texture_create(ctx, &td, &texture), "wall texture");
        meshes.push_back(mesh);
        textures.push_back(texture);
        lc_bake_item item{};
        item.mesh = mesh;
        item.material.base_color[0] = item.material.base_color[1] = item.material.base_color[2] = 1.0f;
        item.material.base_texture = texture;
        items.push_back(item);
    }
    const fs::path scratch = fs::temp_directory_path() / ("lc_bench_" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    auto bake_desc = [&](uint32_t s, lc_mip_mode mips, lc_pixel_format format) {
        lc_bake_desc d{};
        std::copy_n(glm::value_ptr(room.capture), 3, d.position);
        d.size = s;
        d.mips = mips;
        d.format = format;
        d.items = items.data();
        d.item_count = uint32_t(items.size());
        return d;
    };
    // A lit bake's items: the same walls lit by a light inside the room with
    // cubemap shadows from an unlit 128^2 bake of it (what a lit bake of a
    // room with its own shadow probe costs over the unlit one).
    lc_cubemap shadow_cubemap{0};
    const lc_bake_desc shadow_bake = bake_desc(128, LC_MIPS_NONE, LC_FORMAT_RGBA8);
    check(lc_cubemap_bake(ctx, &shadow_bake, &shadow_cubemap), "shadow probe bake");
    lc_probe shadow_probe{0};
    check(lc_test::create_room_probe(ctx, room, shadow_cubemap, true, &shadow_probe), "shadow probe");
    lc_light_desc ld{};
    const glm::vec3 light_at = room.capture + glm::vec3(0.5f, 0.8f, 0.3f);
    std::copy_n(glm::value_ptr(light_at), 3, ld.position);
    ld.shadow_probe = shadow_probe;
    lc_light light{0};
    check(lc_light_create(ctx, &ld, &light), "light");
    std::vector<lc_bake_item> lit_items = items;
    for (lc_bake_item& item : lit_items) {
        item.light = light;
        item.ambient[0] = item.ambient[1] = item.ambient[2] = 0.2f;
    }
    const int bake_reps = 5;  // a bake or an ASTC encode is seconds, not milliseconds
    for (uint32_t s : bench.opt.quick ? std::vector<uint32_t>{256} : std::vector<uint32_t>{128, 256, 512}) {
        const std::string at = "size=" + std::to_string(s);
        std::vector<Config> group;
        // The CPU path (read back, mips on the CPU) and LC_BAKE_ON_GPU's.
        struct Stage {
            const char* name;
            lc_mip_mode mips;
            uint32_t flags;
            bool lit = false;
        };
        const Stage stages[] = {
            {"faces LC_MIPS_NONE", LC_MIPS_NONE, 0},
            {"faces + LC_MIPS_GENERATE", LC_MIPS_GENERATE, 0},
            {"faces + LC_MIPS_FILTERED", LC_MIPS_FILTERED, 0},
            {"on the GPU: faces LC_MIPS_NONE", LC_MIPS_NONE, LC_BAKE_ON_GPU},
            {"on the GPU: faces + LC_MIPS_GENERATE", LC_MIPS_GENERATE, LC_BAKE_ON_GPU},
            {"on the GPU: faces + LC_MIPS_FILTERED", LC_MIPS_FILTERED, LC_BAKE_ON_GPU},
            {"lit, cubemap shadows: faces LC_MIPS_NONE", LC_MIPS_NONE, 0, true},
            {"lit, cubemap shadows, on the GPU: faces LC_MIPS_NONE", LC_MIPS_NONE, LC_BAKE_ON_GPU, true}};
        for (const Stage& stage : stages) {
            Config c;
            c.effect = "bake";
            c.technique = "lc_cubemap_bake";
            c.setting = std::string(stage.name) + " " + at;
            c.baseline = 0;
            lc_bake_desc d = bake_desc(s, stage.mips, LC_FORMAT_RGBA8);
            d.flags = stage.flags;
            if (stage.lit) d.items = lit_items.data();
            c.frame = [ctx, d]() {
                lc_cubemap cubemap{0};
                check(lc_cubemap_bake(ctx, &d, &cubemap), "lc_cubemap_bake");
                check(lc_cubemap_destroy(ctx, cubemap), "cubemap destroy");
            };
            group.push_back(c);
        }
        // What is saved: the filtered chain, in each format a probe can ship in.
        lc_cubemap rgba8{0}, rgba16f{0};
        lc_bake_desc d8 = bake_desc(s, LC_MIPS_FILTERED, LC_FORMAT_RGBA8),
                     d16 = bake_desc(s, LC_MIPS_FILTERED, LC_FORMAT_RGBA16F);
        check(lc_cubemap_bake(ctx, &d8, &rgba8), "bake rgba8");
        check(lc_cubemap_bake(ctx, &d16, &rgba16f), "bake rgba16f");
        struct Save {
            const char* name;
            lc_cubemap cubemap;
            lc_ktx_encoding encoding;
        };
        const Save saves[] = {{"RGBA8", rgba8, LC_KTX_AS_IS},
                              {"RGBA16F", rgba16f, LC_KTX_AS_IS},
                              {"ASTC_4x4", rgba8, LC_KTX_ASTC_4x4},
                              {"ASTC_8x8", rgba8, LC_KTX_ASTC_8x8}};
        std::vector<std::string> paths;
        const size_t first_save = group.size();
        for (const Save& save : saves) {
            const std::string path = (scratch / (std::string(save.name) + "_" + std::to_string(s) + ".ktx")).string();
            paths.push_back(path);
            Config c;
            c.effect = "bake";
            c.technique = "lc_cubemap_save_ktx";
            c.setting = std::string(save.name) + " filtered mips " + at;
            c.baseline = 0;
            c.frame = [ctx, save, path]() {
                lc_ktx_save_desc k{};
                k.path = path.c_str();
                k.encoding = save.encoding;
                check(lc_cubemap_save_ktx(ctx, save.cubemap, &k), "lc_cubemap_save_ktx");
            };
            group.push_back(c);
        }
        // A GPU-baked probe updated within a budget: one step a frame, each
        // frame's median (the step that finishes swaps the textures in), and
        // the frames a full update takes, counted on one untimed update.
        // A filtered chain's texel budget of one level-1 face, (s/2)^2, is
        // the smallest useful one (a step filters at least a face).
        // Each budget its own probe: the group interleaves its rows' frames,
        // and a row must step only the update it began.
        struct Budget {
            lc_mip_mode mips;
            lc_update_budget budget;
        };
        const uint32_t level1_face = (s / 2) * (s / 2);
        std::vector<lc_cubemap> probes;
        for (const Budget& b :
             {Budget{LC_MIPS_GENERATE, {1, 0}}, Budget{LC_MIPS_GENERATE, {2, 0}}, Budget{LC_MIPS_GENERATE, {6, 0}},
              Budget{LC_MIPS_FILTERED, {1, level1_face}}, Budget{LC_MIPS_FILTERED, {6, 0}}}) {
            lc_bake_desc on_gpu = bake_desc(s, b.mips, LC_FORMAT_RGBA8);
            on_gpu.flags = LC_BAKE_ON_GPU;
            lc_cubemap updated{0};
            check(lc_cubemap_bake(ctx, &on_gpu, &updated), "bake on the GPU");
            probes.push_back(updated);
            check(lc_cubemap_update_begin(ctx, updated, &on_gpu), "lc_cubemap_update_begin");
            int frames = 0;
            for (int complete = 0; !complete; ++frames)
                check(lc_cubemap_update_step(ctx, updated, &b.budget, &complete), "lc_cubemap_update_step");
            const uint32_t faces = b.budget.faces;
            Config c;
            c.effect = "bake";
            c.technique = "lc_cubemap_update_step";
            c.setting = "faces=" + std::to_string(faces) + " mip_texels=" + std::to_string(b.budget.mip_texels) +
                        (b.mips == LC_MIPS_FILTERED ? " LC_MIPS_FILTERED" : " LC_MIPS_GENERATE") + " on the GPU " + at;
            c.note = "a full update in " + std::to_string(frames) + " frame(s)";
            c.baseline = 0;
            auto active = std::make_shared<bool>(false);
            const lc_update_budget budget = b.budget;
            c.frame = [ctx, on_gpu, updated, budget, active]() {
                if (!*active) check(lc_cubemap_update_begin(ctx, updated, &on_gpu), "lc_cubemap_update_begin");
                int complete = 0;
                check(lc_cubemap_update_step(ctx, updated, &budget, &complete), "lc_cubemap_update_step");
                *active = !complete;
            };
            group.push_back(c);
        }
        std::vector<Row> measured = measure_group("bake " + at, group, bake_reps, 1);
        for (lc_cubemap probe : probes) check(lc_cubemap_destroy(ctx, probe), "cubemap destroy");
        for (size_t i = 0; i < measured.size(); ++i) {
            if (i >= first_save && i < first_save + paths.size()) {
                const auto bytes = fs::file_size(paths[i - first_save]);
                measured[i].setting += " bytes=" + std::to_string(bytes);
                measured[i].note = "bytes per probe (KTX file, all mip levels)";
            }
            bench.rows.push_back(measured[i]);
        }
        check(lc_cubemap_destroy(ctx, rgba8), "destroy");
        check(lc_cubemap_destroy(ctx, rgba16f), "destroy");
    }
    for (uint32_t s : bench.opt.quick ? std::vector<uint32_t>{256} : std::vector<uint32_t>{128, 256, 512})
        filtered_chain(bench, s, bake_reps);
    fs::remove_all(scratch);
    check(lc_light_destroy(ctx, light), "light destroy");
    check(lc_probe_destroy(ctx, shadow_probe), "probe destroy");
    check(lc_cubemap_destroy(ctx, shadow_cubemap), "cubemap destroy");
    for (lc_mesh m : meshes) check(lc_mesh_destroy(ctx, m), "mesh destroy");
    for (lc_texture t : textures) check(lc_texture_destroy(ctx, t), "texture destroy");
}

}  // namespace lc_bench
