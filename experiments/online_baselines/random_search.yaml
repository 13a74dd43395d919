# Random search: the baseline of tol-revolve's earlier offline runs (input/ and input-20/,
# --disable-evolution): each generation 15 new random robots are evaluated, each alone for
# 12 s, and the best 15 of all so far survive. Nothing is inherited, so it shows what
# sampling alone finds with the same budget.
# Budget: 15 + 199·15 = 3000 births (evaluations), as the online run's 3000 births.
# Source: tol-revolve 3ee67ab, scripts/offline-evolve/offline_evolve.py with
# disable_evolution=1 (generate_population each generation, keep_parents True, survivors
# sorted by fitness); the rest as plus_15_15.yaml (the thesis's 15-robot settings, fitness
# online_old_revolve, the online demo's genotype). The thesis's 15-robot baseline is
# random.yaml (random parents and survivors) instead.
# Run: `revolve evolve experiments/online_baselines/random_search.yaml`: about 3-5 minutes on
# 2 cores, plus the report (a 300-birth cut ran in 28 s, 0.09 s per birth, on a 2-core AMD
# EPYC busy with other work).
name: random_search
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
  random_offspring: true   # new random robots every generation, no mating
  size: 15
  offspring: 15
  generations: 200
  tournament_size: 4
  parent_selection: tournament_without_replacement  # select_parents: random.sample, best of 4
  management: steady_state                          # keep_parents: sort all, keep the best 15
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
