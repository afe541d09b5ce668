#pragma once
// From a case file to a finished run: read, override, validate, construct, run.
#include <Teuchos_ParameterList.hpp>

#include "framework/modules/module.hpp"
#include "framework/parallel/communicator.hpp"
#include "framework/run/run_options.hpp"

namespace ispg {

/// Reads the case file, applies --set overrides and validates it against the framework
/// and the modules of `registry`. Throws InputError on any problem.
Teuchos::ParameterList load_case(const RunOptions& options, const ModuleRegistry& registry);

/// The output folder of a run: --output, else output.directory, else output/<case.name>.
std::string output_directory(const Teuchos::ParameterList& validated_case, const RunOptions& options);

/// Runs the case; returns the process exit status (0 on success). Throws on failure.
int run_case(const RunOptions& options, const Communicator& comm, const ModuleRegistry& registry);

}  // namespace ispg
