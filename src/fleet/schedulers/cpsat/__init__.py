"""OR-Tools CP-SAT back-end (optional intervals, circuits for travel), split by concern:
grid (integer time), variables, constraints, objective, hint, model (build/extract), incumbents,
shop (the job-shop phase), diagnose (infeasibility reasons), options and solver (the Scheduler,
`fleet.schedulers.cpsat.solver.CpSatScheduler`). Importing the package does not import OR-Tools:
the portfolio gives greedy's schedule first and loads CP-SAT only when there is time for it."""
