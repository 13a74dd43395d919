# (15+1): the steady-state offline baseline of Hupkes' thesis ("plus_gradual"). Each
# generation one child of tournament-of-4 parents is evaluated alone for 12 s and the best 15
# of the 16 survive.
# Budget: 15 + 2985·1 = 3000 births (evaluations). tol-revolve ran num_generations=2991
# (15 + 2990 = 3005 births) and its plots cut at births <= 3000 (summarize.R: births = gen + 15
# for plus-gradual); 2986 generations is that cut.
# Source: tol-revolve 3ee67ab, scripts/offline-evolve/offline_evolve.py with
# input-15/plus_gradual.conf (population_size=15, num_children=1, num_generations=2991,
# world_step_size=0.003). Everything else as plus_15_15.yaml (tol defaults, fitness
# online_old_revolve, the online demo's genotype).
# Run: `revolve evolve experiments/online_baselines/plus_15_1.yaml`: about 5 minutes on
# 2 cores, plus the report (a 300-birth cut ran in 30 s, 0.10 s per birth, on a 2-core AMD
# EPYC: one evaluation per generation, so one core works at a time).
name: plus_15_1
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
  offspring: 1
  generations: 2986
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
