// The body of the molecule-reader targets: parse the text, make the blob of its atoms, build its
// term BVH as a render would, and cast and shade one ray at the first atom.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "accel/scene_accel.h"
#include "core/error.h"
#include "scene/load_molecule.h"

namespace raycast::fuzz {

template <class Parser>
int fuzzMolecule(const std::uint8_t* data, std::size_t size, Parser parse) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::vector<MoleculeAtom> atoms;
    try {
        atoms = parse(text);
    } catch (const Error&) {
        return 0;
    }
    if (atoms.empty()) return 0;
    std::vector<BlobTerm> terms;
    for (const MoleculeAtom& atom : atoms) terms.push_back(atomTerm(atom, 0.5));
    Scene scene;
    scene.blobs.push_back(makeBlob(terms, 0.5, true));
    scene.objects.push_back({{ShapeKind::Blob, 0}, 0});
    const SceneAccel accel(scene);
    TraversalScratch scratch;
    Hit hit;
    const Ray ray{atoms[0].position - Vec3{0, 0, 10}, Vec3{0, 0, 1}};
    if (accel.intersect(ray, 0.0, 1e30, hit, rootEntry, scratch)) accel.surfaceAt(hit, ray.at(hit.surface.t), scratch);
    return 0;
}

}  // namespace raycast::fuzz
