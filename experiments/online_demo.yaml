# Online evolution (Revolve's paper experiment, scheme C, made small): a population of
# direct-tree robots with CPG brains is born, evaluated while it lives, mates and is culled in
# one running world. `revolve evolve experiments/online_demo.yaml` takes about 2 minutes on 2
# cores and writes output/online_demo/ (run_0/: Revolve's CSV records and the snapshot; the
# database; report/fitness_births.png, population.png, arena.mp4, the best robot).
name: online_demo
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
  crossover_probability: 0.5
simulation:
  world: worlds/plane.world
  model_path: [models]
online:                   # the paper's settings (scheme C), but for these:
  birth_limit: 120        # the paper: 3000 births
  snapshot_interval: 50.0 # 100 s
