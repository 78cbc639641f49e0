// The one line of a failed MPI start-up (core/parallel/mpi_start_report): Open MPI's specific
// help block names the cause whichever order its blocks arrive in; its generic "MPI_INIT
// failed" block alone gives its sentence and the details it lists; a report without help text
// gives its first "***" line.
#include <catch2/catch.hpp>

#include <string>

#include "core/parallel/mpi_start_report.hpp"

using namespace meshfree;

namespace {

const std::string kRule =
    "--------------------------------------------------------------------------\n";
const std::string kSpecific = kRule +
                              "A requested component was not found, or was unable to be "
                              "opened.  This\nmeans that this component is either not "
                              "installed.\n\nHost:      vm\nFramework: pml\n" +
                              kRule;
const std::string kGeneric =
    kRule +
    "It looks like MPI_INIT failed for some reason; your parallel process is\nlikely to "
    "abort.  There are many reasons.\n\n  mca_pml_base_open() failed\n  --> Returned \"Not "
    "found\" (-13) instead of \"Success\" (0)\n" +
    kRule;
const std::string kMarked =
    "[vm:26439] *** An error occurred in MPI_Init_thread\n"
    "[vm:26439] *** on a NULL communicator\n";

}  // namespace

TEST_CASE("a failed MPI start-up is summed up by the help block that names its cause",
          "[core][parallel][quick]") {
  const std::string specific = "A requested component was not found, or was unable to be opened.";
  CHECK(mpi_start_reason(kSpecific + kGeneric + kMarked) == specific);
  CHECK(mpi_start_reason(kGeneric + kSpecific + kMarked) == specific);
  CHECK(mpi_start_reason(kGeneric + kMarked) ==
        "It looks like MPI_INIT failed for some reason; your parallel process is likely to "
        "abort. mca_pml_base_open() failed --> Returned 'Not found' (-13) instead of 'Success' "
        "(0)");
  CHECK(mpi_start_reason(kMarked) == "An error occurred in MPI_Init_thread");
  CHECK(mpi_start_reason("orted: cannot start\n") == "orted: cannot start");
}
