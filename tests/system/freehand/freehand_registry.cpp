#include "freehand_registry.h"

#include "builtin_registry.h"
#include "teleop/direct_feedback/direct_feedback.h"
#include "teleop/operator/simulated_operator.h"
#include "teleop/passthrough/passthrough.h"

namespace teleop::test {

BlockRegistry freehand_registry() {
  BlockRegistry r = builtin_registry();
  r.add(op::block_info(), DeviceFactoryFn(op::create_device));
  r.add(passthrough::block_info(), ControllerFactoryFn(passthrough::make_controller));
  r.add(direct_feedback::block_info(), FeedbackFactoryFn(direct_feedback::make_feedback));
  return r;
}

}  // namespace teleop::test
