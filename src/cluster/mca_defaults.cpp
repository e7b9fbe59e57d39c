#include "cluster/mca_defaults.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace raycast {
namespace {

std::string_view trimmed(std::string_view s) {
    const std::size_t first = s.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

bool choosesLayer(std::string_view value) {
    value = trimmed(value);
    if (value.empty()) return false;
    if (value.front() != '^') return true;              // names the layer to use
    return value.find("ob1") != std::string_view::npos;  // an exclusion that rules out ob1
}

bool fileChoosesMessageLayer(const std::string& path) {
    std::ifstream in(path);
    if (!in) return false;
    std::stringstream text;
    text << in.rdbuf();
    return choosesMessageLayer(text.str());
}

// Open MPI's parameter files, as it reads them: the list in mca_param_files when set, else the
// user's file and the installation's.
bool parameterFilesChooseMessageLayer() {
    std::string files;
    if (const char* list = std::getenv("OMPI_MCA_mca_param_files")) {
        files = list;
    } else {
        if (const char* home = std::getenv("HOME")) files = std::string(home) + "/.openmpi/mca-params.conf";
        files += std::string(":") + RAYCAST_MPI_SYSCONFDIR + "/openmpi-mca-params.conf";
    }
    std::string_view rest = files;
    while (!rest.empty()) {
        const std::size_t colon = rest.find(':');
        if (const std::string_view path = rest.substr(0, colon); !path.empty() && fileChoosesMessageLayer(std::string(path)))
            return true;
        rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
    }
    return false;
}

// Every rank on this machine, as Open MPI's launcher says (other launchers say nothing: no default).
bool jobIsOnThisMachine() {
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
    return size && local && std::string_view(size) == std::string_view(local);
}

}  // namespace

bool choosesMessageLayer(std::string_view parameterFile) {
    while (!parameterFile.empty()) {
        const std::size_t end = parameterFile.find('\n');
        std::string_view line = parameterFile.substr(0, end);
        parameterFile = end == std::string_view::npos ? std::string_view() : parameterFile.substr(end + 1);
        line = trimmed(line.substr(0, line.find('#')));
        const std::size_t equals = line.find('=');
        if (equals == std::string_view::npos) continue;
        const std::string_view name = trimmed(line.substr(0, equals));
        if ((name == "pml" || name == "mtl") && choosesLayer(line.substr(equals + 1))) return true;
    }
    return false;
}

void chooseMcaDefaults() {
    setenv("OMPI_MCA_mpi_yield_when_idle", "0", 0);
    const bool chosen = std::getenv("OMPI_MCA_pml") || std::getenv("OMPI_MCA_mtl") || parameterFilesChooseMessageLayer();
    if (!chosen && jobIsOnThisMachine()) setenv("OMPI_MCA_pml", "ob1", 0);
}

}  // namespace raycast
