// Error checks of GL calls. In debug builds every call is checked: the context is a debug
// context whose synchronous debug output (KHR_debug, core in GL 4.3) reports each GL error at the
// call that raised it, and the callback stops the program there with the driver's message, as the
// Khronos samples' checks do. Release builds check what can fail on a correct program (running out
// of memory, an allocation beyond a limit) where it can happen, with checkGl.
#pragma once

namespace raycast::gpu {

#ifdef NDEBUG
inline constexpr bool glDebugChecks = false;
#else
inline constexpr bool glDebugChecks = true;
#endif

// Installs the debug-output callback on the current context (debug builds; nothing otherwise).
void enableDebugChecks();

// Throws GpuError naming `what` when the GL error flag is set (GL_OUT_OF_MEMORY: the device ran out
// of memory), and clears it.
void checkGl(const char* what);

}  // namespace raycast::gpu
