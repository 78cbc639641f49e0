add_library(meshfree_adapt
  refinement_indicator.cpp
  scaled_second_derivative_indicator.cpp
  dyadic_line.cpp
  delaunay_nodes.cpp
  domain_nodes.cpp
  delaunay_cells.cpp
  box_nodes.cpp
  spacing_layout.cpp
  solution_transfer.cpp
  graded_layouts.cpp
  node_layouts.cpp
)
# CGAL stays inside adapt's .cpp files (CONVENTIONS): linked privately.
target_link_libraries(meshfree_adapt PUBLIC meshfree_operators PRIVATE CGAL::CGAL)
