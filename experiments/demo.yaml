# A short demonstration experiment: direct-tree robots with CPG brains, evolved for speed on
# Revolve's plane world. `revolve evolve experiments/demo.yaml` (about 3 minutes on 2 cores).
name: demo
seed: 7
genotype: direct_tree
genotype_config:
  min_parts: 4
  max_parts: 14
  init_n_parts_mu: 8
  init_n_parts_sigma: 2
  mutation_p_mutate_oscillators: 0.5
  mutation_p_mutate_oscillator: 0.5
population:
  size: 12
  offspring: 12
  generations: 8
  tournament_size: 2
  management: steady_state
  crossover_probability: 0.5
simulation:
  world: worlds/plane.world
  model_path: [models]
  evaluation_time: 12
  grace_time: 1
  fitness: displacement_velocity
evaluator:
  type: process
  timeout: 120
