// The DFG "flow around a cylinder" channel (Schäfer & Turek 1996: [0, 2.2] x [0, 0.41], a
// cylinder of diameter 0.1 at (0.2, 0.2), a parabolic inflow of peak `peak`, an outflow on the
// right) as a geometry file for the flow tests, with spacing h, h_cylinder on the cylinder and
// the refinement's growth.
#pragma once

#include <filesystem>
#include <fstream>

inline void write_dfg_geometry(const std::filesystem::path& file, double h, double h_cylinder,
                               double growth, double peak) {
  std::ofstream(file) << "dimension = 2\n[spacing]\nh = " << h
                      << "\n[[spacing.refine]]\nboundary = \"cylinder\"\nh = " << h_cylinder
                      << "\ngrowth = " << growth
                      << "\n[[shape]]\ntype = \"rectangle\"\nlo = [0.0, 0.0]\n"
                         "hi = [2.2, 0.41]\nname = \"wall\"\n"
                         "sides = { left = \"inlet\", right = \"outlet\" }\n"
                         "[[shape]]\ntype = \"disc\"\ncombine = \"difference\"\n"
                         "center = [0.2, 0.2]\nradius = 0.05\nname = \"cylinder\"\n"
                         "[boundary]\ninlet = { type = \"inflow\", profile = \"parabolic\", "
                         "from = [0.0, 0.0], to = [0.0, 0.41], max = "
                      << peak
                      << " }\nwall = { type = \"wall\" }\ncylinder = { type = \"wall\" }\n"
                         "outlet = { type = \"outflow\" }\n";
}
