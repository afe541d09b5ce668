#include "framework/run/case_schema.hpp"

#include "framework/kernels/kernel_factory.hpp"
#include "framework/linalg/solver_parameters.hpp"
#include "framework/modules/module.hpp"
#include "framework/params/declare.hpp"
#include "framework/scene/block_generator.hpp"

namespace ispg {

Teuchos::ParameterList framework_valid_parameters() {
  using namespace params;
  Teuchos::ParameterList v("case");

  auto& c = add_section(v, "case", "What this case is");
  add_text(c, "name", "case", "Short name of the case, used for the output folder and in summary.json");
  add_text(c, "description", "", "One line on what the case computes");
  add_text(c, "units", "", "The consistent unit system of the case, for the reader (e.g. kg-mm-ms)");

  auto& scene = add_section(v, "scene", "The fluid particles and the domain");
  declare_block_parameters(add_named_sections(scene, "blocks", "Blocks of fluid particles, each a lattice in a box, sphere or cylinder"));
  auto& domain = add_section(scene, "domain", "The computational domain (needed for periodic axes)");
  add_text_array(domain, "periodic", {}, "Periodic axes, e.g. [x, y]", {"x", "y", "z"});
  add_real_array(domain, "min", {0, 0, 0}, "length", "Lower corner of the periodic box", 3);
  add_real_array(domain, "max", {1, 1, 1}, "length", "Upper corner of the periodic box", 3);

  auto& m = add_section(v, "material", "Fluid properties (the paper's *MAT_IFPD)");
  add_real(m, "density", 1.0, "mass/length^3", "Fluid density RO", 1e-300);
  add_real(m, "viscosity", 0.0, "mass/(length time)", "Dynamic viscosity DYNVIS", 0.0);
  add_real(m, "surface_tension", 0.0, "force/length", "Surface tension coefficient SURFTEN", 0.0);

  auto& d = add_section(v, "discretization", "Kernel, shape functions and quadrature");
  add_choice(d, "kernel", "cubic_box", kernel_names(),
             "Kernel function; cubic_box is the cubic B-spline with tensor-product support (LS-DYNA's default)");
  add_real_array(d, "dilation", {1.5, 1.5, 1.5}, "spacing",
                 "Normalized dilation parameters DX, DY, DZ: support radius over particle spacing "
                 "(the paper recommends 1.4 to 1.8)", 3, 1.0, 6.0);
  add_real_array(d, "quadratic_dilation", {0.0, 0.0, 0.0}, "spacing",
                 "Dilation of quadratic-basis shape functions when they need a larger support than the linear "
                 "ones (e.g. the quadratic Laplacian of the incompressible module); 0 = the same as dilation",
                 3, 0.0, 6.0);
  add_choice(d, "basis", "linear", {"linear", "quadratic"},
             "Polynomial basis of the moving-least-squares shape functions (the paper: linear)");
  add_choice(d, "quadrature", "direct_nodal", {"direct_nodal"},
             "Quadrature of the weak forms (the paper: direct nodal integration)");
  add_real(d, "neighbour_skin", 0.15, "support",
           "Extra search radius, as a fraction of the support, so neighbour lists and operator graphs "
           "can be reused until a particle has moved half of it", 0.0, 1.0);
  add_integer(d, "sort_interval", 20, "Re-sort particles by cell every this many neighbour rebuilds (memory locality)", 1);
  add_real(d, "max_support_growth", 1.44, "",
           "A particle whose neighbourhood is degenerate (a particle that ran ahead of the others) gets its "
           "shape functions on supports scaled by 1.2, 1.44, ... up to this factor, within the neighbour "
           "lists; 1 = report it at once",
           1.0, 3.0);
  add_boolean(d, "shepard_fallback", false,
              "A particle whose neighbourhood is still degenerate on the largest grown support gets Shepard "
              "(zeroth-order) shape functions until it rejoins the others, instead of stopping the run "
              "(counted in the metric shepard_rows); false = stop the run as unstable");
  add_boolean(d, "reduced_basis_fallback", false,
              "Before Shepard functions, a degenerate particle of the linear basis gets the linear basis in the "
              "plane (or along the line) its neighbours span: consistent gradients along a single layer, such as "
              "the rim of a contact line or the tip of a surge (counted in the metric reduced_basis_rows)");
  // The linear-basis threshold: on a cubic lattice (cubic spline, sphere support) rcond_1
  // of the moment matrix is 0.046 inside, 0.021 on a face and 0.019 at a corner at dilation
  // 1.5 (0.012-0.025 at the corners for dilations 1.3-2.0), so no lattice point grows; an
  // outer layer that has drifted 0.2 spacings away from the next reads 0.008. At the old
  // threshold 1e-10 such points kept shape functions with huge gradients: the 11-per-edge
  // cube_to_sphere run blew up at t = 0.21 (the velocity divergence grew 55-fold in one
  // step); at 1e-3 it lasted to 0.56, at 3e-3 it reached t = 1.5 with one burst, at 5e-3 and
  // 1e-2 smoothly. The default 3e-3 is the largest that keeps the Taylor-Green pressure order
  // (between 24 and 32 cells it fell to 0.27 at 5e-3 and -0.35 at 1e-2); free-surface cases
  // set 1e-2 (README: Ill-conditioned shape functions). The quadratic basis is far worse
  // conditioned on the same lattice (3.9e-3 inside at dilation 2.0), hence its own threshold.
  add_real(d, "min_reciprocal_condition", 3e-3, "",
           "Linear-basis moment matrices with a smaller reciprocal condition number are ill-conditioned: the point's "
           "support grows (max_support_growth), else it is reported",
           0.0, 1.0);
  add_real(d, "quadratic_min_reciprocal_condition", 1e-10, "",
           "The same for quadratic-basis moment matrices (the Laplacian table)", 0.0, 1.0);

  auto& t = add_section(v, "time", "Time stepping and when to stop");
  add_real(t, "end_time", 1.0, "time", "Simulated time at which the run stops", 0.0);
  add_integer(t, "max_steps", 1000000000, "The run stops after this many steps", 0);
  add_real(t, "dt", 1e-3, "time", "Time step (initial step when step_control is adaptive)", 1e-300);
  add_choice(t, "step_control", "adaptive", {"fixed", "adaptive"},
             "fixed: always dt; adaptive: the largest step the modules' stability limits allow, times safety");
  add_real(t, "safety", 0.5, "", "Fraction of the modules' stability limit used by the adaptive control", 1e-6, 1.0);
  add_real(t, "max_dt", 1e300, "time", "Largest step the adaptive control takes", 1e-300);
  add_real(t, "min_dt", 1e-12, "time", "A step below this stops the run as unstable", 0.0);
  add_real(t, "growth", 1.2, "", "Largest ratio of one adaptive step to the previous one", 1.0);
  add_boolean(t, "stop_at_steady_state", false, "Stop when every module reports a steady state");

  auto& o = add_section(v, "output", "What is written, where and how often");
  add_text(o, "directory", "", "Output folder (default: output/<case.name>; --output overrides)");
  add_real(o, "interval", 0.0, "time", "Simulated time between particle outputs (0: initial and final state only)", 0.0);
  add_text_array(o, "fields", {}, "Particle fields written (empty: all fields marked for output)");
  add_integer(o, "history_every", 1, "Steps between rows of history.csv", 1);
  add_integer(o, "checkpoint_every", 0, "Steps between checkpoints (0: none but the final and crash checkpoints)", 0);
  add_real(o, "checkpoint_wall_seconds", 900.0, "s", "Also checkpoint when this much wall time passed since the last one", 1.0);
  add_integer(o, "checkpoint_keep", 2, "Checkpoints kept on disk (older ones are removed)", 1);
  add_choice(o, "progress", "auto", {"auto", "bar", "log", "none"},
             "auto: a progress bar on a terminal, plain log lines otherwise");
  add_real(o, "log_interval", 10.0, "s", "Wall seconds between progress log lines", 0.0);

  auto& s = add_section(v, "stability", "Detection of numerical blow-up");
  add_integer(s, "check_every", 1, "Steps between NaN/Inf checks of positions, velocities and pressure", 1);
  add_real(s, "max_speed", 1e30, "length/time", "A particle faster than this stops the run as unstable", 0.0);
  add_real(s, "max_speed_ratio", 1.0, "",
           "The largest particle speed, over the fastest motion the modules' physics drives at the particle scale "
           "(surface tension: the shortest capillary wave's phase speed), above which a step is fast; 0 = no check",
           0.0);
  add_integer(s, "max_fast_steps", 10,
              "Consecutive fast steps (max_speed_ratio) that stop the run as unstable, the state before them saved "
              "(fast_motion_watch.hpp says why not one)",
              0);
  add_real(s, "max_courant", 2.0, "",
           "A particle whose speed after a step times that step is more than this many spacings stops the run as "
           "unstable, the state before the step saved (time_loop.cpp says why); 0 = no check",
           0.0);

  auto& solver = add_named_sections(v, "solvers",
      "Linear solvers by name (e.g. pressure, viscosity); keys not given take the module's defaults",
      /*fill_defaults=*/false);
  solver.setParameters(linear_solver_valid_parameters());
  return v;
}

Teuchos::ParameterList case_valid_parameters(const ModuleRegistry& registry) {
  using namespace params;
  Teuchos::ParameterList v = framework_valid_parameters();
  auto& modules = add_section(v, "modules", "Physics modules of this case; only those listed are constructed and run");
  for (const auto& f : registry) {
    auto& sub = add_section(modules, f.name, f.summary, /*optional=*/true);
    // Assignment, not setParameters(): that one rebuilds nested sublists without their
    // specs, so a module's own sections (and named sections) would go unchecked. The
    // entry of `sub` keeps its own spec (optional section) either way.
    const std::string name = sub.name();
    sub = f.valid_parameters();
    sub.setName(name);
  }
  return v;
}

}  // namespace ispg
