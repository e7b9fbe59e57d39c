// GLSL generated from an Implicit surface's parsed expression (shader metaprogramming, as in
// Knoll et al. 2009, "Fast Ray Tracing of Arbitrary Implicit Surfaces with Interval and Affine
// Arithmetic"): the postfix program that the CPU evaluates (geometry/expr.h) becomes straight-line
// GLSL, one temporary per instruction, in three arithmetics of src/gpu/shaders/interval.glsl:
//   vec2 implicitAt_K(vec3 p, vec3 v)              f and df/dt at p along v (Newton steps)
//   vec4 implicitRange_K(vec3 lo, vec3 hi, vec3 v)  F and F' over the box [lo, hi] (root isolation)
//   vec4 implicitGradient_K(vec3 p)                 f and grad f at p (normals)
// Constants are enclosed in float intervals that hold the double the CPU uses.
#pragma once

#include <string>

#include "geometry/expr.h"
#include "gpu/scene_buffers.h"
#include "scene/scene.h"

namespace raycast::gpu {

// The three functions for `f`, named with suffix `_K` for K = `index`.
std::string expressionGlsl(const Expression& f, int index);

// Every drawn Implicit surface's functions (objects and CSG operands), in the order of
// buffers.implicitShapes, and the dispatchers implicitAt, implicitRange and implicitValueGradient
// (f and grad f) taking that order's index first; "" when the scene has none.
std::string implicitFunctionsGlsl(const Scene& scene, const SceneBuffers& buffers);

}  // namespace raycast::gpu
