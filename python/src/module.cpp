// armbench._core: the C++ armbench in Python (the package python/armbench wraps it: run() with
// pandas, the gymnasium-style Env). One function per part (bindings.hpp).
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "armbench's C++ core: the RV-M1 model (Model), the Bullet plant with its drive trains (Plant), the "
      "controller core (Controller), case files (Case) and the case runner (run_case). Units: mm for the "
      "slide J1, degrees for J2..J6, volts, amperes; arrays are NumPy float64.";
  armbench::python::bind_errors(m);
  armbench::python::bind_model(m);
  armbench::python::bind_plant(m);
  armbench::python::bind_controller(m);
  armbench::python::bind_case(m);
  armbench::python::bind_run(m);
  armbench::python::bind_export(m);
  // Where the committed model files are: the installed copy and, in a build tree, the source's
  // (armbench._paths picks the first that exists).
  m.attr("_models_install_dir") = ARMBENCH_MODELS_INSTALL_DIR;
#ifdef ARMBENCH_MODELS_SOURCE_DIR
  m.attr("_models_source_dir") = ARMBENCH_MODELS_SOURCE_DIR;
#else
  m.attr("_models_source_dir") = "";
#endif
#ifdef ARMBENCH_VERSION
  m.attr("__version__") = ARMBENCH_VERSION;
#endif
}
