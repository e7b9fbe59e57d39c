// A fixture for IncludeRulesCatchCrossings: geometry reaching up into accel.
#include "accel/bvh.h"
#include "core/vec.h"
