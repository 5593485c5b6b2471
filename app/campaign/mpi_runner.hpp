#pragma once
/// \file
/// `mpirun -np K robosmc campaign FILE --out DIR [--resume] [--shard i/N]`: the campaign's runs
/// spread over K processes, on one machine or many (docs/campaigns.md, "Across machines"). Rank 0
/// owns the database and hands out one run at a time to whichever rank asks (runs differ in cost,
/// so no fixed split), computes runs itself on a second thread, writes every record as the threads
/// path does, then the statistics; the records and summary.json are those of the serial
/// campaign, bit for bit.
///
/// MPI is initialised only when OpenMPI's launcher says this process is one of several
/// (OMPI_COMM_WORLD_SIZE > 1, read before MPI_Init), so the plain command never touches MPI.
/// Built without ROBOSMC_MPI, the same launch exits 2 saying so (on rank 0 only).

#include <iosfwd>

#include "app/campaign/run_campaign.hpp"

namespace robosmc::app {

/// This process's place in an mpirun launch, from the launcher's environment (OpenMPI's
/// OMPI_COMM_WORLD_SIZE and OMPI_COMM_WORLD_RANK), read without initialising MPI: size 1 and
/// rank 0 when not launched by mpirun.
struct MpiLaunch {
  int size = 1;
  int rank = 0;
};
MpiLaunch mpi_launch();

/// True in the build with the MPI backend (ROBOSMC_MPI=ON).
bool mpi_backend_built();

/// `robosmc campaign` on every rank of an mpirun world of more than one process; returns this
/// rank's exit status. Rank 0 writes the progress, the tables and the one message of bad input
/// (exit 2 on every rank) or of a failure (exit 1 on rank 0, and on a worker whose run threw).
/// --jobs above 1 and --only are bad input here (one run per rank at a time; --only is one run).
int run_campaign_mpi(const Registry& registry, const CampaignOptions& options, std::ostream& out,
                     std::ostream& err);

}  // namespace robosmc::app
