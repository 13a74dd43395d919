# MAP-Elites over two of Revolve's morphological measures: the archive keeps the fastest robot
# of every (limbs, length of limbs) cell. `revolve evolve experiments/map_elites_demo.yaml`
# takes about 2 minutes on 2 cores and writes output/map_elites_demo/ (database, report with
# archive.png, qd.png and fitness.png); `--dashboard` shows the archive live.
name: map_elites_demo
seed: 7
genotype: direct_tree
genotype_config:
  min_parts: 4
  max_parts: 16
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
  algorithm: map_elites
  size: 20          # generation 0: random robots
  offspring: 20     # each later generation: children of elites
  generations: 25
  crossover_probability: 0.5
  archive:
    measures: [limbs, length_of_limbs]
    bins: [10, 10]
    ranges: [[0, 1], [0, 1]]
    selection: curiosity
simulation:
  world: worlds/plane.world
  model_path: [models]
  evaluation_time: 20
  grace_time: 1
  fitness: displacement_velocity
evaluator:
  type: process
  timeout: 120
