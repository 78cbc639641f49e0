// meshfree flow --t-end: the unsteady flow on a geometry (problems/common/flow_march, the
// projection march) from the steady state on the generated nodes, disturbed in the wake;
// forces.csv, the shedding figures (problems/common/shedding), checkpoints and --restart.
#pragma once

#include "problems/cases/geometry_flow.hpp"
#include "problems/common/case_run.hpp"

namespace meshfree {

GeometryFlowResult unsteady_flow_steps(CaseRun& run, const GeometryFlowParams& params);

}  // namespace meshfree
