// gltf_scene: loads a glTF 2.0 scene, bakes a local cubemap probe of it with
// the module's generation stage and renders frames offscreen into PNGs.
// See tools/gltf_scene/README.md.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "gltf_writer.h"
#include "localcube/platform.h"
#include "measure.h"
#include "module_scene.h"
#include "scene.h"

namespace {

const char* const kUsage =
    "usage: gltf_scene FILE.gltf|FILE.glb [options]\n"
    "       gltf_scene --write-example FILE.gltf|FILE.glb\n"
    "Loads a glTF 2.0 scene, bakes a local cubemap probe of it and writes frames as PNGs;\n"
    "or, with --measure, measures what each of the module's settings costs and how far it is\n"
    "from the Embree ground truth on that scene.\n"
    "  --out DIR        where frame_000.png ... go (default: .)\n"
    "  --size N         image size in pixels, square (default 512)\n"
    "  --frames N       frames, the camera circling the target (default 1)\n"
    "  --camera ex,ey,ez,tx,ty,tz   eye and target (default: outside the bounds, looking at the probe)\n"
    "  --probe cx,cy,cz,minx,miny,minz,maxx,maxy,maxz   capture point and proxy box\n"
    "                   (default: fitted to the scene's bounds, captured at their centre)\n"
    "  --light x,y,z[,radius]   a point or sphere light (default: none, frames unlit)\n"
    "  --cube N         the probe's face size (default 256)\n"
    "  --backend egl|osmesa     the offscreen GL backend (default: the first that starts)\n"
    "  --measure        instead of frames: time every setting (cubemap size, box, sphere or\n"
    "                   infinite, per-vertex correction, mips and roughness, and with --light\n"
    "                   shadow softness, the radius rule and shadow maps) against the infinite\n"
    "                   cubemap and measure its error against the Embree truth of the same view\n"
    "                   (--size, default here 256); writes summary.csv, summary.md and Pareto\n"
    "                   plots into --out and prints the table and a recommendation\n"
    "  --budget E       with --measure: the error budget, mean error in 0-255 units, as E or\n"
    "                   E/255 (default 2/255): the cheapest setting within it is named\n"
    "  --quick          with --measure: fewer settings, rounds and repeats\n"
    "  --write-example FILE   writes the example scene (the tests' room, its mirror floor of\n"
    "                   roughness 0.2) as .gltf or .glb, and exits\n"
    "  --help           this text\n";

struct Options {
    std::string file, out_dir = ".", example;
    uint32_t size = 512, frames = 1, cube = 256;
    bool has_size = false, has_camera = false, has_probe = false, has_light = false;
    bool measure = false, quick = false;
    double budget = 2.0;
    std::string command;  // as given, for --measure's report
    float camera[6] = {}, probe[9] = {}, light[4] = {};
    lc_platform_backend backend = LC_PLATFORM_AUTO;
};

// Parses "a,b,c" into between `least` and `most` finite floats.
bool parse_floats(const char* text, float* out, int least, int most, int* count) {
    int n = 0;
    const char* p = text;
    while (*p) {
        char* end = nullptr;
        const float v = std::strtof(p, &end);
        if (end == p || !std::isfinite(v) || n == most) return false;
        out[n++] = v;
        p = end;
        if (*p == ',') {
            ++p;
            if (!*p) return false;
        } else if (*p) {
            return false;
        }
    }
    *count = n;
    return n >= least;
}

bool parse_count(const char* text, uint32_t least, uint32_t most, uint32_t* out) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(text, &end, 10);
    if (end == text || *end || text[0] == '-' || v < least || v > most) return false;
    *out = uint32_t(v);
    return true;
}

// Returns 0 to go on, 1 for an error (printed), 2 for --help (printed).
int parse(int argc, char** argv, Options* o) {
    auto bad = [](const std::string& what) {
        std::fprintf(stderr, "gltf_scene: %s (see --help)\n", what.c_str());
        return 1;
    };
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--help" || arg == "-h") {
            std::fputs(kUsage, stdout);
            return 2;
        }
        if (arg == "--measure" || arg == "--quick") {
            (arg == "--measure" ? o->measure : o->quick) = true;
            continue;
        }
        if (arg.rfind("--", 0) != 0) {
            if (!o->file.empty()) return bad("more than one file: '" + o->file + "' and '" + arg + "'");
            o->file = arg;
            continue;
        }
        if (i + 1 >= argc) return bad(arg + " needs a value");
        const char* value = argv[++i];
        int n = 0;
        if (arg == "--out") {
            o->out_dir = value;
        } else if (arg == "--size") {
            if (!parse_count(value, 16, 4096, &o->size))
                return bad("--size wants 16..4096, not '" + std::string(value) + "'");
            o->has_size = true;
        } else if (arg == "--budget") {
            std::string text = value;
            const size_t slash = text.find("/255");
            if (slash != std::string::npos && slash + 4 == text.size()) text.resize(slash);
            char* end = nullptr;
            o->budget = std::strtod(text.c_str(), &end);
            if (text.empty() || *end || !std::isfinite(o->budget) || o->budget < 0.0 || o->budget > 255.0)
                return bad("--budget wants a mean error in 0..255, as E or E/255, not '" + std::string(value) + "'");
        } else if (arg == "--write-example") {
            o->example = value;
        } else if (arg == "--frames") {
            if (!parse_count(value, 1, 10000, &o->frames))
                return bad("--frames wants 1..10000, not '" + std::string(value) + "'");
        } else if (arg == "--cube") {
            if (!parse_count(value, 4, 4096, &o->cube))
                return bad("--cube wants 4..4096, not '" + std::string(value) + "'");
        } else if (arg == "--camera") {
            if (!parse_floats(value, o->camera, 6, 6, &n)) return bad("--camera wants 6 numbers ex,ey,ez,tx,ty,tz");
            o->has_camera = true;
        } else if (arg == "--probe") {
            if (!parse_floats(value, o->probe, 9, 9, &n))
                return bad("--probe wants 9 numbers cx,cy,cz,minx,miny,minz,maxx,maxy,maxz");
            // What lc_probe_create would refuse, said here as the option's error.
            for (int axis = 0; axis < 3; ++axis) {
                const float c = o->probe[axis], lo = o->probe[3 + axis], hi = o->probe[6 + axis];
                if (!(lo < hi)) return bad("--probe: the box's min must be below its max on every axis");
                if (c < lo || c > hi) return bad("--probe: the capture point must lie inside the box");
            }
            o->has_probe = true;
        } else if (arg == "--light") {
            if (!parse_floats(value, o->light, 3, 4, &n) || o->light[3] < 0.0f) {
                return bad("--light wants x,y,z or x,y,z,radius (radius >= 0)");
            }
            o->has_light = true;
        } else if (arg == "--backend") {
            const std::string name = value;
            if (name == "egl") {
                o->backend = LC_PLATFORM_EGL_SURFACELESS;
            } else if (!lc_platform_backend_from_name(value, &o->backend)) {
                return bad("--backend wants egl or osmesa, not '" + name + "'");
            }
        } else {
            return bad("unknown option " + arg);
        }
    }
    for (int i = 0; i < argc; ++i) o->command += std::string(i ? " " : "") + argv[i];
    if (!o->example.empty()) return 0;
    if (o->file.empty()) return bad("no glTF file given");
    if (o->quick && !o->measure) return bad("--quick is for --measure");
    if (o->measure && !o->has_size) o->size = 256;
    return 0;
}

void log_line(lc_log_level level, const char* message, void*) {
    if (level == LC_LOG_ERROR || level == LC_LOG_WARNING) std::fprintf(stderr, "gltf_scene: localcube: %s\n", message);
}

// The module writes linear RGB; a PNG holds sRGB (what viewers show).
void encode_srgb(std::vector<uint8_t>* rgba8) {
    uint8_t table[256];
    for (int i = 0; i < 256; ++i) {
        const double c = i / 255.0;
        const double encoded = c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
        table[i] = uint8_t(std::lround(encoded * 255.0));
    }
    for (size_t i = 0; i < rgba8->size(); ++i) {
        if (i % 4 != 3) (*rgba8)[i] = table[(*rgba8)[i]];
    }
}

// The frame's camera: frame k of n turns the eye about the target's vertical axis.
lc_gltf::Camera frame_camera(const lc_gltf::Camera& start, uint32_t k, uint32_t n) {
    lc_gltf::Camera c = start;
    const float angle = 6.2831853f * float(k) / float(n);
    const glm::vec3 d = start.eye - start.target;
    c.eye = start.target + glm::vec3(d.x * std::cos(angle) + d.z * std::sin(angle), d.y,
                                     -d.x * std::sin(angle) + d.z * std::cos(angle));
    return c;
}

// --write-example: the example scene, as .glb or (any other name) .gltf.
int write_example(const std::string& path) {
    const lc_gltf::GltfWriter scene = lc_gltf::make_example_scene(false, 0.2f);
    const bool glb = path.size() > 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    if (!(glb ? scene.write_glb(path) : scene.write_gltf(path))) {
        std::fprintf(stderr, "gltf_scene: cannot write %s\n", path.c_str());
        return 1;
    }
    std::fprintf(stderr, "gltf_scene: wrote the example scene to %s\n", path.c_str());
    return 0;
}

int run(const Options& o) {
    auto fail = [](const std::string& what) {
        std::fprintf(stderr, "gltf_scene: %s\n", what.c_str());
        return 1;
    };
    if (!o.example.empty()) return write_example(o.example);
    std::fprintf(stderr, "gltf_scene: loading %s\n", o.file.c_str());
    lc_gltf::Scene scene;
    std::string error;
    if (!lc_gltf::load_gltf(o.file, &scene, &error)) return fail(error);
    for (const std::string& w : scene.warnings)
        std::fprintf(stderr, "gltf_scene: warning: %s: %s\n", o.file.c_str(), w.c_str());
    std::fprintf(stderr, "gltf_scene: %zu instances of %zu meshes, %zu textures\n", scene.instances.size(),
                 scene.meshes.size(), scene.textures.size());

    lc_gltf::ProbePlacement probe = lc_gltf::fit_probe(scene);
    if (o.has_probe) {
        probe.capture = glm::vec3(o.probe[0], o.probe[1], o.probe[2]);
        probe.box_min = glm::vec3(o.probe[3], o.probe[4], o.probe[5]);
        probe.box_max = glm::vec3(o.probe[6], o.probe[7], o.probe[8]);
    }
    lc_gltf::Camera camera = lc_gltf::default_camera(scene, probe);
    if (o.has_camera) {
        camera.eye = glm::vec3(o.camera[0], o.camera[1], o.camera[2]);
        camera.target = glm::vec3(o.camera[3], o.camera[4], o.camera[5]);
    }
    lc_gltf::Light light;
    light.position = glm::vec3(o.light[0], o.light[1], o.light[2]);
    light.radius = o.light[3];

    mkdir(o.out_dir.c_str(), 0755);  // an existing folder is fine; a failure shows at the first write
    lc_platform_desc pd{};
    pd.backend = o.backend;
    pd.width = pd.height = o.size;
    char platform_error[256] = "";
    lc_platform* platform = lc_platform_create(&pd, platform_error, sizeof platform_error);
    if (!platform) return fail(std::string("no offscreen GL: ") + platform_error);
    lc_context_desc cd{};
    cd.get_proc_address = lc_platform_get_proc_address;
    cd.loader_user = platform;
    cd.log = log_line;
    lc_context* ctx = nullptr;
    if (lc_context_create(&cd, &ctx) != LC_OK) {
        lc_platform_destroy(platform);
        return fail("lc_context_create failed");
    }
    int status = 0;
    {
        lc_gltf::ModuleScene module;
        lc_gltf::Settings settings;
        settings.cube_size = o.cube;
        if (o.has_light && light.radius > 0.0f) settings.shadows = lc_gltf::Shadows::kCubemapAreaLight;
        if (!module.create(ctx, scene, probe, o.has_light ? &light : nullptr, &error)) {
            status = fail(o.file + ": " + error);
        } else if (o.measure) {
            lc_gltf::MeasureOptions mo;
            mo.out = o.out_dir;
            mo.size = o.size;
            mo.budget = o.budget;
            mo.quick = o.quick;
            mo.command = o.command;
            status = lc_gltf::measure(platform, module, scene, camera, o.has_light ? &light : nullptr, mo);
        } else {
            std::fprintf(stderr, "gltf_scene: baking the probe (%u^2 faces)\n", o.cube);
            if (!module.prepare(settings, &error)) status = fail(o.file + ": " + error);
        }
        std::vector<uint8_t> pixels(size_t(o.size) * o.size * 4);
        for (uint32_t k = 0; k < o.frames && status == 0 && !o.measure; ++k) {
            std::fprintf(stderr, "gltf_scene: frame %u/%u\n", k + 1, o.frames);
            lc_platform_clear(platform, 0.0f, 0.0f, 0.0f, 1.0f);
            if (!module.draw(frame_camera(camera, k, o.frames), settings, lc_gltf::View::kFrame, &error)) {
                status = fail(o.file + ": " + error);
                break;
            }
            char name[32];
            std::snprintf(name, sizeof name, "frame_%03u.png", k);
            const std::string path = o.out_dir + "/" + name;
            if (!lc_platform_read_rgba8(platform, pixels.data())) {
                status = fail("cannot read the frame back");
                break;
            }
            encode_srgb(&pixels);
            if (!lc_platform_write_png(path.c_str(), o.size, o.size, pixels.data()))
                status = fail("cannot write " + path);
        }
    }
    lc_context_destroy(ctx);
    lc_platform_destroy(platform);
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    const int parsed = parse(argc, argv, &options);
    if (parsed == 2) return 0;
    if (parsed != 0) return 1;
    return run(options);
}
