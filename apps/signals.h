// The one piece of process-wide state the CLI keeps: a signal (SIGINT, SIGTERM) arrived. Simulation code never
// sees it; the run loop's on_sample callback turns it into an orderly "error termination".
#pragma once

namespace ped::app {

/// Installs the handlers for SIGINT and SIGTERM.
void catch_signals();
/// True once a signal arrived.
bool interrupted();

}  // namespace ped::app
