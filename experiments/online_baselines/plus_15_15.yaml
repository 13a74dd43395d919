# (15+15): the offline baseline of Hupkes' thesis and the Revolve paper that keeps the parents.
# Each generation 15 children of tournament-of-4 parents are evaluated, each alone for 12 s,
# and the best 15 of parents and children survive.
# Budget: 15 + 199·15 = 3000 births (evaluations), as the online run's 3000 births.
# Source: tol-revolve 3ee67ab, scripts/offline-evolve/offline_evolve.py with
# input-15/plus.conf (population_size=15, num_children=15, keep_parents default True,
# num_generations default 200, world_step_size=0.003) and the tol defaults
# (tournament_size=4, evaluation_time=12, warmup_time=0, pose_update_frequency=5,
# controller_update_rate=8). Fitness: Robot.fitness, the online formula (online_old_revolve).
# Genotype and variation: the online demo's (experiments/online_demo.yaml), so that an online
# run of that file at the paper's 3000 births is compared at equal settings.
# Run: `revolve evolve experiments/online_baselines/plus_15_15.yaml`: about 3 minutes on
# 2 cores, plus the report (a 300-birth cut of this file ran in 17 s, 0.057 s per birth, on a
# 2-core AMD EPYC; later robots may be larger and slower).
name: plus_15_15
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
