// Error checks of GL calls. In debug builds, and in any build run with RAYCAST_GL_DEBUG=1 in the
// environment (the test suite sets it), every call is checked: the context is a debug context
// whose synchronous debug output (KHR_debug, core in GL 4.3) reports each GL error at the call
// that raised it, and the callback stops the program there with the driver's message, as the
// Khronos samples' checks do. Otherwise only what can fail on a correct program (running out of
// memory, an allocation beyond a limit) is checked where it can happen, with checkGl.
#pragma once

namespace raycast::gpu {

// Whether every call is checked (a debug build, or RAYCAST_GL_DEBUG=1).
bool glDebugChecks();

// Installs the debug-output callback on the current context when glDebugChecks().
void enableDebugChecks();

// Throws GpuError naming `what` when the GL error flag is set (GL_OUT_OF_MEMORY: the device ran out
// of memory), and clears it.
void checkGl(const char* what);

}  // namespace raycast::gpu
