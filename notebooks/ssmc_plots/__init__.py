"""Figures of the ssmc result store (docs/notebooks.md), one module per figure family.

The store is read through the ssmc Python module (`ssmc.read_results`: the C++ ResultStore holds
every query of the schema, docs/experiments.md) and summarised through `ssmc.pareto` (the
intervals, non-dominated filters and hypervolumes of `ssmc report`); matplotlib draws.

  style        sizes, colours, labels, legends, saving (PNG 300 dpi and PDF)
  store        Store and Study: one study's finished runs, metrics, curves, fronts, trajectories
  summaries    medians, intervals, non-dominated sets, hypervolumes and their shares
  episodes     the secrecy-episode study
  comparison   the algorithm comparison study
  sweeps       the P_max, I_0 and hyper-parameter sweeps
  appendices   appendices A to D

A study missing from the database is not an error of the notebook: `Store.study` prints one
message naming the study and the sweep command that produces it, and returns None.
"""
from .style import (CLAIRVOYANT_SOURCES, DOUBLE_COLUMN_IN, F1_LABEL, F2_LABEL, HV_OFFSET,
                    KIND_ORDER, PAPER_STYLE, PARAMETER_LABELS, PNG_DPI, REFERENCE_SOLVERS,
                    SINGLE_COLUMN_IN, SOLVER_COLOURS, VESSEL_COLOURS, base_name, colour, display,
                    figure_dir, save, skipped, use_paper_style)
from .store import READING_KEY, READINGS, Store, StoreError, Study, open_study, reading, sweep_command
from .summaries import (band, clairvoyant_front, clairvoyant_runs, hypervolume, hypervolume_frame,
                        mean_ci, nondominated, run_hv_shares, run_hypervolumes)
from .episodes import secrecy_vs_optimum_figure, uav_vs_non_uav_figure
from .comparison import (comparison_bars_figure, convergence_figure, hypervolume_box_figure,
                         pareto_fronts_figure, reward_curves)
from .sweeps import hyperparameter_figure, not_swept, sweep_figure
from .appendices import (constraint_figure, ground_track_km, latency_figure, multi_uav_figure,
                         scenario_figure)
