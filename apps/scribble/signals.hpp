// SIGINT/SIGTERM: the first signal sets a flag that progress callbacks turn into cancellation
// (the stage throws Cancelled, main prints one line and exits 2). A stage that reports no
// progress for a while — a blocking read of a FIFO, a decoder, one long Cairo stroke — is
// stopped by a watchdog: one second after the signal the handler of SIGALRM removes the
// pending temporary output, prints the same line and exits 2. A second signal does that at once.
#pragma once

namespace scribble::cli {

void install_signal_handlers();
bool interrupted();
// Called once main has its one-line message to print: the watchdog must not print a second.
void stop_watchdog();

// Standard streams closed at start are reopened (so no file opened later can take their
// descriptor); a closed standard output is reopened on a device that refuses writes, and
// writes to it fail with "standard output is closed".
void guard_standard_streams();

}  // namespace scribble::cli
