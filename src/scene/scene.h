// The validated scene: plain data built from the scene file's blocks (scene/build.h).
// Nothing here reads files or knows the text format.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/transform.h"
#include "core/vec.h"
#include "geometry/registry.h"
#include "scene/animation.h"
#include "scene/texture.h"

namespace raycast {

struct ImageSettings {
    int    width      = 640;  // W, pixels
    int    height     = 480;  // H, pixels
    Colour background = {};   // colour of rays that hit nothing
    int    samples    = 1;    // samples per pixel
    int    maxDepth   = 5;    // reflection rays are traced while depth < maxDepth
};

struct CameraSettings {
    Vec3   position = {0, 0, 0};   // o
    Vec3   lookAt   = {0, 0, -1};  // l = normalize(lookAt - position)
    Vec3   up       = {0, 1, 0};   // approximate up u
    double fovY     = 60;          // full vertical field of view in degrees (2 theta)
    double aperture = 0;           // thin lens diameter (0: pinhole)
    double focalDistance = 0;      // distance along l of the plane in focus (0: |lookAt - position|)
};

struct Light {
    enum class Kind { Point, Directional };
    Kind   kind      = Kind::Point;
    Vec3   position  = {};         // point lights
    Vec3   direction = {0, -1, 0}; // directional lights: unit direction the light travels
    Colour intensity = {1, 1, 1};  // I, no falloff
    double radius    = 0;          // point lights: > 0 makes a disc facing the shaded point
    int    samples   = 16;         // shadow rays per shading point to a disc light

    // An area light: a point light with a radius, sampled by `samples` shadow rays.
    bool isDisc() const { return kind == Kind::Point && radius > 0; }
};

struct Material {
    int    id         = -1;               // the scene file's Id (-1: the default material)
    Colour diffuse    = {0.8, 0.8, 0.8};
    Colour ambient    = {0, 0, 0};
    Colour specular   = {0, 0, 0};
    double shininess  = 32;
    double reflection = 0;                // 0..1
    // The diffuse colour's variation over a surface (scene/texture.h):
    enum class Pattern : std::uint8_t { None, Checker };
    static constexpr std::uint32_t noMap = ~0u;
    Pattern       pattern      = Pattern::None;
    Colour        diffuse2     = {0.2, 0.2, 0.2};  // the checker's odd cells
    double        patternScale = 1;                // the checker's cell size
    std::uint32_t diffuseMap   = noMap;            // index into Scene::textures
    double        mapScale     = 1;                // the image's size in texture coordinates
    Colour transmission = {0, 0, 0};      // weight of the refracted ray
    double ior          = 1;              // index of refraction of the inside
    bool   fresnel      = false;          // weights from the dielectric Fresnel equations
    Colour absorption   = {0, 0, 0};      // Beer's law inside, per unit length
};

struct Object {
    static constexpr std::uint32_t untransformed = ~0u;

    ShapeRef      shape;
    std::uint32_t material;                   // index into Scene::materials (0 is the default material)
    std::uint32_t transform = untransformed;  // index into Scene::transforms: where the shape, given in
                                              // its own coordinates, stands in the world
};

// A Blob whose File holds a molecular trajectory (several frames of an .xyz, several models of a
// PDB or mmCIF file): frame k of the animation shows model k, the last model past the end
// (showFrame, scene/animation.h, puts a frame's model in place).
struct BlobTrajectory {
    std::uint32_t  blob;       // index into Scene::blobs, which holds model 1 until showFrame
    std::vector<BlobTerm> terms;  // the block's terms in model 1, before makeBlob: its Atom blocks', then the file's atoms
    std::uint32_t  firstAtom;  // terms[firstAtom + i] is the file's atom i
    std::vector<std::vector<Vec3>> laterModels;  // models 2, 3, ...: the centres of the file's atoms
    SourceLocation where;      // of the File key, for messages
    std::size_t models() const { return 1 + laterModels.size(); }
};

// The surfaces are ShapeArrays' per-kind arrays (geometry/registry.h: scene.spheres, scene.meshes, ...).
struct Scene : ShapeArrays {
    std::string           file;       // scene file path, for messages
    std::vector<std::string> inputs;  // files the scene read besides itself (meshes, molecules): never an output
    ImageSettings         image;
    CameraSettings        camera;     // frame 0's, unless the animation's keyframes set its keys
    AnimationSettings     animation;
    std::vector<Light>    lights;
    std::vector<Material> materials = {Material{}};  // [0] is the default material
    std::vector<Object>   objects;                    // object id = index here (--aov id)
    std::vector<Transform> transforms;   // of the objects not placed as their shapes are given
    std::vector<TriangleMesh> meshData;  // one per distinct mesh file, shared by its instances (`meshes`)
    std::vector<Texture>  textures;   // the materials' DiffuseMap images, one per distinct file
    std::vector<BlobTrajectory> trajectories;  // the blobs that move from frame to frame, each with as many models
};

}  // namespace raycast
