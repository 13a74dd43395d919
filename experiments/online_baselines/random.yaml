# Random baseline, (15+15) without fitness: Hupkes' thesis baseline for its 15-robot runs.
# Each generation 15 children of two parents drawn at random are evaluated alone for 12 s, and
# 15 of parents and children, drawn at random, survive: fitness is measured, never used, so
# the population drifts (a random walk through genotype space, not a search for fresh random
# robots).
# Budget: 15 + 199·15 = 3000 births (evaluations).
# Source: tol-revolve 3ee67ab, scripts/offline-evolve/offline_evolve.py with
# input-15/baseline.conf (disable_selection=1: parents random.sample(parents, 2);
# disable_fitness=1: random.shuffle of parents + children, keep 15; keep_parents default
# True). (tol-revolve's older input/ and input-20/ baselines, with populations of 10 and 20,
# were random search instead: disable_evolution=1, new random robots every generation.)
# Everything else as plus_15_15.yaml (tol defaults, fitness online_old_revolve, the online
# demo's genotype).
# Run: `revolve evolve experiments/online_baselines/random.yaml`: about 2-3 minutes on
# 2 cores, plus the report (a 300-birth cut ran in 13 s, 0.044 s per birth, on a 2-core AMD
# EPYC).
name: random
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
  tournament_size: 4  # unused: parents are drawn at random
  parent_selection: random  # disable_selection: random.sample(parents, 2)
  management: random        # disable_fitness: shuffle parents + children, keep 15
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
