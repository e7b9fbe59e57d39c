// The viewer's playback of an animation: which frame a playback clock shows, and the timeline
// line drawn over the picture. Window-free, so it is tested (tests/viewer_test.cpp).
#pragma once

#include <string>

namespace raycast {

inline constexpr double playbackFps = 24;  // an animation's frames per second when the viewer plays it

// The frame of an animation of `frames` frames after `seconds` of playback, looping.
int frameAtPlayback(double seconds, int frames);
// The playback clock that shows `frame` (its middle), to go on from there.
double playbackAtFrame(int frame);

// "frame  12/119 |####....| Space: pause": the frame shown, where it lies in the animation, and
// what the Space key does now.
std::string timelineLine(int frame, int frames, bool playing);

}  // namespace raycast
