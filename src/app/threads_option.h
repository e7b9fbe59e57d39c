// The --threads option that `raycast render` and `raycast view` share.
#pragma once

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace raycast {

// Registers -t/--threads (0: every core). A count above the cores this process may use is
// rendered with as many as there are, and the user is told so once, in raycast's words.
CLI::Option* addThreadsOption(CLI::App& command, int& threads);

}  // namespace raycast
