#pragma once
/// \file The engine tests' built-in registry plus the blocks of the freehand scenario
/// (simulated_operator, passthrough, direct), all from their Qt-free libraries.
#include "teleop/engine/registry.h"

namespace teleop::test {

/// builtin_registry() + simulated_operator + passthrough + direct.
BlockRegistry freehand_registry();

}  // namespace teleop::test
