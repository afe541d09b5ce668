// The `ispg` program: runs, checks and documents cases.
#include <mpi.h>

#include <iostream>

#include "app/command_line.hpp"
#include "app/help_text.hpp"
#include "framework/core/error.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/parallel/runtime.hpp"
#include "framework/run/run_case.hpp"
#include "physics/registry.hpp"

int main(int argc, char** argv) {
  ispg::Runtime runtime(&argc, &argv);
  ispg::Communicator comm(MPI_COMM_WORLD);
  ispg::CommandLine cl;
  try {
    cl = ispg::parse_command_line(argc, argv);
  } catch (const ispg::Error& e) {
    if (comm.is_root()) std::cerr << "ispg: " << e.what() << "\n";
    return 2;
  }
  using Command = ispg::CommandLine::Command;
  try {
    switch (cl.command) {
      case Command::Help:
        if (comm.is_root()) ispg::print_help(std::cout);
        return 0;
      case Command::Version:
        if (comm.is_root()) ispg::print_version(std::cout);
        return 0;
      case Command::Describe:
        if (comm.is_root()) ispg::print_description(std::cout, cl.topic);
        return 0;
      case Command::Check:
        ispg::load_case(cl.run, ispg::module_registry());
        if (comm.is_root()) std::cout << cl.run.case_file << ": valid\n";
        return 0;
      case Command::Run:
        return ispg::run_case(cl.run, comm, ispg::module_registry());
    }
  } catch (const ispg::InputError& e) {
    // Errors in the case are found identically on every rank before any parallel work:
    // rank 0 reports them.
    if (comm.is_root()) std::cerr << "ispg: error: " << e.what() << "\n";
    return 1;
  } catch (const ispg::Error& e) {
    // Errors during a run may be local to one rank: that rank reports and aborts the
    // others so nothing hangs.
    std::cerr << "ispg: error on rank " << comm.rank() << ": " << e.what() << "\n";
    if (comm.size() > 1) MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ispg: internal error on rank " << comm.rank() << ": " << e.what() << "\n";
    if (comm.size() > 1) MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
  return 0;
}
