// A fixture for IncludeRulesCatchCrossings: accel including render, and a permitted include.
#include "render/shading.h"
#include "scene/scene.h"
