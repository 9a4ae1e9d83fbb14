"""tribo_sph: the analysis of TRIBO-SPH's runs (Le Van Sang et al., friction of micronscale iron).

The modules, by concern:
    constants  the scene's constants and the paper's numbers
    load       reading a run directory (mu.dat, temps.dat, run.vars, log, walltime)
    stats      statistics of mu(x), stick-slip peaks, temperature rises
    fits       the sigmoid T(t) and the mu(V) fits
    figures    the figures (PNG)
    tables     printed summaries, markdown tables, the update of doc/results.md
    analysis   one run, a study, one run directory: numbers, figures, results.json
    rigid_column  the paper's scene reduced to one rigid column, and the bounds it gives
    contact    friction, heat and the energy budget of the friction-contact scene
    main_job   the main job's accuracy over the whole slide against a reference run

The names below are the friction-iron analysis (examples/friction-iron/analyze.py is its
command line); the other modules are imported by name.  Nothing runs at import.  The command
lines beside the examples and in bench/ import this package: build/env.sh puts the
repository's python/ on PYTHONPATH.
"""

from .constants import (A_CG, L4_PARTICLES, LAYERS, MU_COLUMNS, PAPER, PAPER_L4_HEAT_FJ,
                        PAPER_TANH, PAPER_WORK_FJ, PARTICLE_HEAT_CAPACITY, REGIONS, SIGN_NOTE,
                        SLIDE, TEMP_COLUMNS)
from .load import (RUN_NAME, friction_heat_from_log, last_segment_ok, load_run,
                   read_ave_time, read_walltimes, run_params, run_sort_key, run_time)
from .stats import (find_stick_slip_peaks, layer_rises, orientation, peak_spacing, plateau,
                    steady_mask, steady_stats)
from .fits import (exponential, fit_exponential, fit_sigmoid, fit_tanh, paper_tanh, sigmoid,
                   tanh_form)
from .figures import (fig_layers, fig_mu_cases, fig_mu_temperature, fig_mu_velocity,
                      fig_regions, fig_stick_slip)
from .tables import (DOC_BEGIN, DOC_END, markdown_tables, print_run_summary,
                     print_study_summary, update_doc)
from .analysis import analyze_run, analyze_single, analyze_study, sweep_result

__all__ = [
    "A_CG", "L4_PARTICLES", "LAYERS", "MU_COLUMNS", "PAPER", "PAPER_L4_HEAT_FJ", "PAPER_TANH",
    "PAPER_WORK_FJ", "PARTICLE_HEAT_CAPACITY", "REGIONS", "SIGN_NOTE", "SLIDE", "TEMP_COLUMNS",
    "RUN_NAME", "friction_heat_from_log", "last_segment_ok", "load_run", "read_ave_time",
    "read_walltimes", "run_params", "run_sort_key", "run_time",
    "find_stick_slip_peaks", "layer_rises", "orientation", "peak_spacing", "plateau",
    "steady_mask", "steady_stats",
    "exponential", "fit_exponential", "fit_sigmoid", "fit_tanh", "paper_tanh", "sigmoid",
    "tanh_form",
    "fig_layers", "fig_mu_cases", "fig_mu_temperature", "fig_mu_velocity", "fig_regions",
    "fig_stick_slip",
    "DOC_BEGIN", "DOC_END", "markdown_tables", "print_run_summary", "print_study_summary",
    "update_doc",
    "analyze_run", "analyze_single", "analyze_study", "sweep_result",
]
