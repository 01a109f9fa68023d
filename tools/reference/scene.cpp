// Scene: meshes and textures in an Embree 3 triangle scene.
//
// Each Scene owns its own RTCDevice (no process-wide state): scenes are few
// and built once per test, so a device each costs little and keeps their
// lifetimes independent.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>

#include "reference/reference.h"

namespace lc_ref {
namespace {

const char* error_name(RTCError code) {
    switch (code) {
        case RTC_ERROR_NONE: return "none";
        case RTC_ERROR_UNKNOWN: return "unknown";
        case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
        case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
        case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
        case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
        case RTC_ERROR_CANCELLED: return "cancelled";
    }
    return "?";
}

void report_embree_error(void* /*user*/, RTCError code, const char* message) {
    std::fprintf(stderr, "lc_reference: Embree error (%s): %s\n", error_name(code), message ? message : "");
}

// Fails loudly on an error Embree recorded since the last check (the callback has printed it).
void check_device(RTCDevice device, const char* what) {
    const RTCError code = rtcGetDeviceError(device);
    if (code != RTC_ERROR_NONE) throw std::runtime_error(std::string("lc_reference: Embree failed to ") + what);
}

}  // namespace

struct Scene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::vector<Mesh> meshes;
    std::vector<Texture> textures;
    bool committed = false;
    float extent = 0.0f;

    Impl() {
        device = rtcNewDevice(nullptr);
        if (!device) {
            throw std::runtime_error(std::string("lc_reference: rtcNewDevice failed: ") +
                                     error_name(rtcGetDeviceError(nullptr)));
        }
        rtcSetDeviceErrorFunction(device, report_embree_error, nullptr);
        // Double-sided materials need back-face hits; a build with culling compiled in would hide them.
        if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED)) {
            rtcReleaseDevice(device);
            throw std::runtime_error("lc_reference: this Embree build culls back faces");
        }
    }
    ~Impl() {
        if (scene) rtcReleaseScene(scene);
        rtcReleaseDevice(device);
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    void require_building(const char* call) const {
        if (committed) throw std::logic_error(std::string("lc_reference: Scene::") + call + " after commit()");
    }
    void require_committed() const {
        if (!committed) throw std::logic_error("lc_reference: Scene queried before commit()");
    }

    // Embree copies the data, so the Mesh stays the single source for interpolation.
    void attach_mesh(unsigned int id, const Mesh& mesh) {
        if (mesh.indices.empty()) return;  // nothing to hit; the id simply stays unused
        RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
        auto* triangles = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
            geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), mesh.indices.size() / 3));
        if (!vertices || !triangles) {
            rtcReleaseGeometry(geometry);
            check_device(device, "allocate geometry buffers");
            throw std::runtime_error("lc_reference: Embree returned no geometry buffer");
        }
        for (size_t i = 0; i < mesh.positions.size(); ++i) {
            for (int c = 0; c < 3; ++c) vertices[3 * i + c] = mesh.positions[i][c];
        }
        std::copy(mesh.indices.begin(), mesh.indices.end(), triangles);
        rtcCommitGeometry(geometry);
        rtcAttachGeometryByID(scene, geometry, id);  // geomID = mesh index, so a hit names its Mesh directly
        rtcReleaseGeometry(geometry);                // the scene holds the reference now
        check_device(device, "build a triangle geometry");
    }
};

Scene::Scene() : impl_(std::make_unique<Impl>()) {}
Scene::~Scene() = default;

int Scene::add_texture(Texture texture) {
    impl_->require_building("add_texture");
    if (texture.width == 0 || texture.height == 0 ||
        texture.rgba8.size() != size_t(texture.width) * texture.height * 4) {
        throw std::invalid_argument("lc_reference: texture needs width * height * 4 bytes and a non-zero size");
    }
    impl_->textures.push_back(std::move(texture));
    return int(impl_->textures.size()) - 1;
}

int Scene::add_mesh(Mesh mesh) {
    impl_->require_building("add_mesh");
    const size_t vertex_count = mesh.positions.size();
    if (mesh.indices.size() % 3 != 0) throw std::invalid_argument("lc_reference: index count is not a multiple of 3");
    for (uint32_t index : mesh.indices) {
        if (index >= vertex_count) throw std::invalid_argument("lc_reference: index past the last vertex");
    }
    if (!mesh.normals.empty() && mesh.normals.size() != vertex_count) {
        throw std::invalid_argument("lc_reference: normals must be empty or one per vertex");
    }
    if (!mesh.texcoords.empty() && mesh.texcoords.size() != vertex_count) {
        throw std::invalid_argument("lc_reference: texcoords must be empty or one per vertex");
    }
    if (mesh.texture < -1 || mesh.texture >= int(impl_->textures.size())) {
        throw std::invalid_argument("lc_reference: mesh names a texture that was not added");
    }
    impl_->meshes.push_back(std::move(mesh));
    return int(impl_->meshes.size()) - 1;
}

void Scene::commit() {
    impl_->require_building("commit");
    impl_->scene = rtcNewScene(impl_->device);
    check_device(impl_->device, "create a scene");
    // Robust (watertight) traversal: a ray along the shared diagonal of a quad must not slip between its triangles.
    rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
    for (size_t i = 0; i < impl_->meshes.size(); ++i) impl_->attach_mesh(unsigned(i), impl_->meshes[i]);
    rtcCommitScene(impl_->scene);
    check_device(impl_->device, "commit the scene");

    RTCBounds bounds;
    rtcGetSceneBounds(impl_->scene, &bounds);
    const glm::vec3 size(bounds.upper_x - bounds.lower_x, bounds.upper_y - bounds.lower_y,
                         bounds.upper_z - bounds.lower_z);
    impl_->extent = glm::all(glm::greaterThanEqual(size, glm::vec3(0.0f))) ? glm::length(size) : 0.0f;
    impl_->committed = true;
}

float Scene::extent() const {
    impl_->require_committed();
    return impl_->extent;
}

Hit Scene::intersect(glm::vec3 origin, glm::vec3 direction, float t_near) const {
    impl_->require_committed();
    Hit hit;
    if (direction == glm::vec3(0.0f)) return hit;  // no ray to follow

    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query{};
    query.ray.org_x = origin.x;
    query.ray.org_y = origin.y;
    query.ray.org_z = origin.z;
    query.ray.dir_x = direction.x;
    query.ray.dir_y = direction.y;
    query.ray.dir_z = direction.z;
    query.ray.tnear = std::max(t_near, 0.0f);
    query.ray.tfar = std::numeric_limits<float>::infinity();
    query.ray.mask = ~0u;
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &context, &query);
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;

    const Mesh& mesh = impl_->meshes[query.hit.geomID];
    const uint32_t* corner = &mesh.indices[size_t(query.hit.primID) * 3];
    // Embree's (u, v) weight vertices 1 and 2.
    const float w1 = query.hit.u, w2 = query.hit.v, w0 = 1.0f - w1 - w2;
    const glm::vec3 &p0 = mesh.positions[corner[0]], &p1 = mesh.positions[corner[1]], &p2 = mesh.positions[corner[2]];

    hit.hit = true;
    hit.mesh = int(query.hit.geomID);
    hit.t = query.ray.tfar;
    hit.position = origin + hit.t * direction;
    // Our own normal from the winding: Embree's Ng has its own sign convention.
    hit.geometric_normal = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    hit.front_face = glm::dot(hit.geometric_normal, direction) <= 0.0f;
    hit.shading_normal = hit.geometric_normal;
    if (!mesh.normals.empty()) {
        const glm::vec3 n = w0 * mesh.normals[corner[0]] + w1 * mesh.normals[corner[1]] + w2 * mesh.normals[corner[2]];
        if (glm::dot(n, n) > 0.0f) hit.shading_normal = glm::normalize(n);  // degenerate normals: keep the flat one
    }
    if (!hit.front_face) hit.shading_normal = -hit.shading_normal;
    if (!mesh.texcoords.empty()) {
        hit.texcoord = w0 * mesh.texcoords[corner[0]] + w1 * mesh.texcoords[corner[1]] + w2 * mesh.texcoords[corner[2]];
    }
    return hit;
}

bool Scene::occluded(glm::vec3 origin, glm::vec3 direction, float t_near, float t_far) const {
    impl_->require_committed();
    if (direction == glm::vec3(0.0f)) return false;  // no ray to block
    t_near = std::max(t_near, 0.0f);
    if (!(t_far > t_near)) return false;  // an empty (or NaN) interval holds no surface

    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay query{};
    query.org_x = origin.x;
    query.org_y = origin.y;
    query.org_z = origin.z;
    query.dir_x = direction.x;
    query.dir_y = direction.y;
    query.dir_z = direction.z;
    query.tnear = t_near;
    query.tfar = t_far;
    query.mask = ~0u;
    rtcOccluded1(impl_->scene, &context, &query);
    return query.tfar == -std::numeric_limits<float>::infinity();  // how Embree marks a blocked ray
}

glm::vec3 Scene::color_along(glm::vec3 origin, glm::vec3 direction, float t_near) const {
    return color_at(intersect(origin, direction, t_near));
}

glm::vec3 Scene::color_at(const Hit& hit) const {
    if (!hit.hit) return glm::vec3(0.0f);
    const Mesh& mesh = impl_->meshes[size_t(hit.mesh)];
    // A texture needs texcoords to be looked up; without them the mesh shows its flat colour.
    if (mesh.texture >= 0 && !mesh.texcoords.empty()) {
        return sample_linear(impl_->textures[size_t(mesh.texture)], hit.texcoord, mesh.wrap);
    }
    return mesh.color;
}

const Mesh& Scene::mesh(int index) const {
    if (index < 0 || index >= int(impl_->meshes.size())) throw std::out_of_range("lc_reference: no such mesh");
    return impl_->meshes[size_t(index)];
}

}  // namespace lc_ref
