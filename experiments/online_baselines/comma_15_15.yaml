# (15,15): the offline baseline of Hupkes' thesis and the Revolve paper that discards the
# parents. Each generation 15 children of tournament-of-4 parents are evaluated, each alone for
# 12 s, and replace the 15 parents.
# Budget: 15 + 199·15 = 3000 births (evaluations), as the online run's 3000 births.
# Source: tol-revolve 3ee67ab, scripts/offline-evolve/offline_evolve.py with
# input-15/comma.conf (population_size=15, num_children=15, keep_parents=False). That file
# asks for num_generations=1000, but the thesis plots (offline-evolve/summarize.R) keep only
# births <= 3000, i.e. its first 200 generations: the budget used here. Everything else as
# plus_15_15.yaml (tol defaults, fitness online_old_revolve, the online demo's genotype).
# Run: `revolve evolve experiments/online_baselines/comma_15_15.yaml`: about 3 minutes on
# 2 cores, plus the report (a 300-birth cut ran in 15 s, 0.050 s per birth, on a 2-core AMD
# EPYC).
name: comma_15_15
seed: 11
genotype: direct_tree
genotype_config:
  min_parts: 5
  max_parts: 14
  init_n_parts_mu: 9
  init_n_parts_sigma: 3
  mutation_p_duplicate_subtree: 0.2
  mutation_p_delete_subtree: 0.2
  mutation_p_swap_subtree: 0.2
  mutation_p_mutate_oscillators: 0.8
  mutation_p_mutate_oscillator: 0.5
  mutate_oscillator_period_sigma: 0.2
  mutate_oscillator_phase_sigma: 0.2
population:
  size: 15
  offspring: 15
  generations: 200
  tournament_size: 4
  parent_selection: tournament_without_replacement  # select_parents: random.sample, best of 4
  management: generational                          # keep_parents=False: children only
  crossover_probability: 0.5
simulation:
  world: worlds/plane.world
  model_path: [models]
  evaluation_time: 12          # tol evaluation_time; offline, no warm-up
  grace_time: 0
  timestep: 0.003              # world_step_size
  controller_update_rate: 8
  pose_update_frequency: 5
  z_start: 0.0                 # inserted resting on the ground (z = −bbox.min.z)
  fitness: online_old_revolve  # 5·straight-line speed + path speed, 0 above 1 m/s
evaluator:
  type: process
  timeout: 120
