# A short demonstration experiment: direct-tree robots with CPG brains, evolved for speed on
# Revolve's plane world. `revolve evolve experiments/demo.yaml` takes a few minutes on 2 cores
# and writes output/demo/ (database, report/fitness.png, the best robot).
name: demo
seed: 7
genotype: direct_tree
genotype_config:
  min_parts: 5
  max_parts: 16
  init_n_parts_mu: 10
  init_n_parts_sigma: 3
  mutation_p_duplicate_subtree: 0.2
  mutation_p_delete_subtree: 0.2
  mutation_p_swap_subtree: 0.2
  mutation_p_mutate_oscillators: 0.8
  mutation_p_mutate_oscillator: 0.5
  mutate_oscillator_period_sigma: 0.2
  mutate_oscillator_phase_sigma: 0.2
population:
  size: 20
  offspring: 20
  generations: 25
  tournament_size: 2
  management: steady_state
  crossover_probability: 0.5
simulation:
  world: worlds/plane.world
  model_path: [models]
  evaluation_time: 20
  grace_time: 1
  fitness: displacement_velocity
evaluator:
  type: process
  timeout: 120
