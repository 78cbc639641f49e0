// One run per output folder (output/output_lock): a second lock on a held folder is refused
// naming the holder, a released one can be taken again, the temporary files a killed run left
// are removed; and a new VTK series clears the frames of an earlier run of its case only.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/common/errors.hpp"
#include "output/output_lock.hpp"
#include "output/vtk_series_writer.hpp"

using namespace meshfree;
namespace fs = std::filesystem;

namespace {
void touch(const fs::path& p) { std::ofstream(p) << "x"; }
}  // namespace

TEST_CASE("an output folder takes one run at a time", "[output][lock][quick]") {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / "output_lock";
  fs::remove_all(dir);
  fs::create_directories(dir);
  touch(dir / ".tmp-99999-heat_0003.vtu");  // left by a killed run
  {
    const OutputLock first(dir);
    CHECK_FALSE(fs::exists(dir / ".tmp-99999-heat_0003.vtu"));
    CHECK_THROWS_AS(OutputLock(dir), InputError);
    CHECK_THROWS_WITH(OutputLock(dir),
                      Catch::Contains("another meshfree run (pid") && Catch::Contains("--out"));
  }
  CHECK_NOTHROW(OutputLock(dir));  // released with the first
}

TEST_CASE("a new VTK series clears the earlier frames of its case", "[output][vtk][quick]") {
  const fs::path dir = fs::path(MESHFREE_TEST_SCRATCH) / "stale_frames";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f :
       {"demo_0007.vtu", "demo.pvd", "other_0001.vtu", "demo_notes.vtu", "summary.json"})
    touch(dir / f);
  const VtkSeriesWriter writer(dir, "demo");
  CHECK_FALSE(fs::exists(dir / "demo_0007.vtu"));
  CHECK_FALSE(fs::exists(dir / "demo.pvd"));
  CHECK(fs::exists(dir / "other_0001.vtu"));
  CHECK(fs::exists(dir / "demo_notes.vtu"));
  CHECK(fs::exists(dir / "summary.json"));
}
