#include "core/nodes/part_conditions.hpp"

#include <string>

#include "core/common/errors.hpp"

namespace meshfree {

void apply_part_conditions(NodeSet& nodes, const std::vector<PartCondition>& conditions) {
  if (conditions.empty()) return;
  for (Index i = 0; i < nodes.size(); ++i) {
    BoundaryTag tag = nodes.tag(i);
    if (tag.part < 0) continue;
    if (static_cast<std::size_t>(tag.part) >= conditions.size())
      throw RunError("node " + std::to_string(i) + " is on part " + std::to_string(tag.part) +
                     ", beyond the " + std::to_string(conditions.size()) + " conditions");
    const PartCondition& c = conditions[static_cast<std::size_t>(tag.part)];
    // A flow's walls and inflows fix the velocity (Dirichlet), its outflow a derivative.
    tag.kind = c.type == PartCondition::Type::Neumann || c.type == PartCondition::Type::Outflow
                   ? BoundaryKind::Neumann
                   : BoundaryKind::Dirichlet;
    tag.value = c.value;
    nodes.set_tag(i, tag);
  }
}

}  // namespace meshfree
