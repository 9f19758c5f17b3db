"""The jobs: one function per job, each returning a result object, shared by the command line,
the report and the study.

* :func:`~.design.design_vessel` — a vessel row to a certified design in physical terms
  (:func:`~.design.design_robust` for one absorber over several rows);
* :func:`~.assess.assess` — a vessel row in a sea state;
* :func:`~.report.build_design` — a design report of a vessel file;
* :func:`~.study.compute.run_case` — one case of a fleet study (:func:`~.study.run_study`: all);
* :func:`~.paper.build_paper` — the paper's Figures 3–12;
* :mod:`.inputs` — what a user chose, checked and turned into the jobs' inputs.
"""
