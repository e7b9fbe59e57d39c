// How the process is told to stop: SIGINT (a user's Ctrl-C) and SIGTERM (a user, or mpirun ending
// a job after one of its ranks died) only raise these flags, all a signal handler may safely do.
// The render stops at its next tile and nothing is written; an MPI rank stops waiting for the
// other ranks (cluster/mpi_session.h).
#pragma once

#include <atomic>

namespace raycast {

extern std::atomic<int> interruptSignal;  // the signal's number, stored before `interrupted` turns true
extern std::atomic<bool> interrupted;

void installInterruptHandlers();

}  // namespace raycast
