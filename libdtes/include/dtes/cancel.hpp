#pragma once
// Cancelling long work from outside it: a process-wide request flag that the long loops look at between pieces of
// work (dtes::parallel_for before every index, the bead integration between steps), so a run stops within one piece
// and unwinds normally (temporary outputs removed by their destructors, nothing half-written). The CLI never sets
// it (Ctrl-C there ends the process: io_cleanup removes its temporaries); the Python module does, from its SIGINT
// handler, so Ctrl-C in a notebook or a script interrupts a sweep instead of waiting for it to finish.
#include <stdexcept>

namespace dtes {

// What a loop throws when the run was cancelled.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("run cancelled (interrupted)") {}
};

void request_cancel() noexcept;  // async-signal-safe: a lock-free atomic store
void clear_cancel() noexcept;
bool cancel_requested() noexcept;
// Throws Cancelled when a cancel was requested. Never call it from a destructor.
void throw_if_cancelled();

}  // namespace dtes
