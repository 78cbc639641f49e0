// The --geometry option of the cases on a user's domain (nodes, flow): the file, and the
// Geometry read from it once — by the options' check, before MPI starts, so that a bad file
// costs no start-up — and kept for the run. Reading again happens only for another file.
#pragma once

#include <filesystem>
#include <memory>

#include "core/geometry/geometry_file.hpp"

namespace meshfree {

struct GeometryOption {
  std::filesystem::path geometry;  // --geometry
  // The file's geometry, read on the first call (InputError naming what is wrong in it).
  const Geometry& read() const {
    if (!read_ || read_->file != geometry)
      read_ = std::make_shared<const Geometry>(read_geometry(geometry));
    return *read_;
  }

 private:
  mutable std::shared_ptr<const Geometry> read_;
};

}  // namespace meshfree
