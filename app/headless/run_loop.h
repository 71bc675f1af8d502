#pragma once
/// \file Pieces shared by single headless runs and batch trials: the command-line overrides of a
/// run, the interrupt flag (SIGINT/SIGTERM) and the loop that runs a Session to its end.
#include <QString>
#include <QStringList>
#include <optional>

#include "teleop/engine/run_writer.h"
#include "teleop/engine/session.h"
#include "teleop/host/run_options.h"

namespace teleop::app {

using host::run_overrides;  ///< teleop/host/run_options.h

/// Installs the SIGINT/SIGTERM handler that sets the interrupt flag (idempotent).
void install_interrupt_handler();

/// True once SIGINT or SIGTERM arrived (async-signal-safe flag).
bool interrupt_requested() noexcept;

/// Runs `session` to its end (or until interrupt_requested(), then Session::interrupt()),
/// feeding every tick to `writer`, and calls writer.finish(). With `async` the records go
/// through an AsyncRunWriter thread; without, they are written on the calling thread (batch
/// workers, where the other cores run other trials). Both give the same bytes. Returns the
/// loop's wall time in seconds (the value recorded in metrics.json).
double run_session(Session& session, RunWriter& writer, bool async);

}  // namespace teleop::app
