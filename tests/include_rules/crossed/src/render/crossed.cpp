// A fixture for IncludeRulesCatchCrossings: render naming a kind and including the viewer.
#include "viewer/window.h"
bool isMesh(raycast::ShapeRef s) { return s.kind == raycast::ShapeKind::Mesh; }
