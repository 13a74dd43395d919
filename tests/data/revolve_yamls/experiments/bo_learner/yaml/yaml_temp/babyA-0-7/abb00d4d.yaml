---
id: example_babyA
body:
  id          : Core
  type        : Core
  params:
    red: 0.98
    green: 0.98
    blue: 0.98
  children    :
    1:
        slot        : 0
        id          : BodyJoint0
        type        : ActiveHinge
        params:
          red: 0.98
          green: 0.98
          blue: 0.98
        orientation : 90
        children    :
          1:
            slot        : 0
            id          : Body0
            type        : FixedBrick
            params:
              red: 0.04
              green: 0.98
              blue: 0.04
            orientation : -90
            children    :
              1:
                slot        : 0
                id          : BodyJoint1
                type        : ActiveHinge
                params:
                  red: 0.98
                  green: 0.98
                  blue: 0.98
                orientation : 90
                children    :
                  1:
                    slot        : 0
                    id          : Body1
                    type        : FixedBrick
                    params:
                      red: 0.04
                      green: 0.98
                      blue: 0.04
                    orientation : -90
                    children:
                      2:
                        slot        : 0
                        id          : Leg10Joint
                        type        : ActiveHinge
                        params:
                          red: 0.98
                          green: 0.98
                          blue: 0.98
                        orientation : 0
                        children    :
                          1:
                            slot        : 0
                            id          : Leg10
                            type        : FixedBrick
                            params:
                              red: 0.04
                              green: 0.98
                              blue: 0.04
                            orientation : 0
                      3:
                        slot        : 0
                        id          : Leg11Joint
                        type        : ActiveHinge
                        params:
                          red: 0.98
                          green: 0.98
                          blue: 0.98
                        orientation : 0
                        children    :
                          1:
                            slot        : 0
                            id          : Leg11
                            type        : FixedBrick
                            params:
                              red: 0.04
                              green: 0.98
                              blue: 0.04
                            orientation : 0
    2:
      slot        : 0
      id          : Leg00Joint
      type        : ActiveHinge
      params:
        red: 0.98
        green: 0.98
        blue: 0.98
      orientation : 0
      children    :
        1:
          slot        : 0
          id          : Leg00
          type        : FixedBrick
          params:
            red: 0.04
            green: 0.98
            blue: 0.04
          orientation : 0
    3:
      slot        : 0
      id          : Leg01Joint
      type        : ActiveHinge
      params:
        red: 0.98
        green: 0.98
        blue: 0.98
      orientation : 0
      children    :
        1:
          id          : Leg011Joint
          type        : ActiveHinge
          params:
            red: 0.98
            green: 0.98
            blue: 0.98
          orientation : 90
          children    :
            1:
              slot        : 0
              id          : Leg01
              type        : FixedBrick
              params:
                red: 0.04
                green: 0.26
                blue: 0.72
              orientation : -90
              children    :
                1:
                  id          : Leg021Joint
                  type        : ActiveHinge
                  params:
                    red: 0.98
                    green: 0.98
                    blue: 0.98
                  orientation : 0
                  children    :
                    1:
                      slot        : 0
                      id          : Leg02
                      type        : FixedBrick
                      params:
                        red: 0.04
                        green: 0.26
                        blue: 0.72
                      orientation : 0
brain:
  type: bo-cpg
  controller:
    use_frame_of_reference: 0
    load_brain: ""
    reset_neuron_state_bool: "true"
    reset_neuron_random: "false"
    abs_output_bound: 1.0
    signal_factor_all: 4.0
    signal_factor_mid: 2.5
    signal_factor_left_right: 2.5
    range_lb: -1.5
    range_ub: 1.5
    init_neuron_state: 0.707
  learner:
    n_init_samples: 10
    init_method: LHS
    kernel_noise: 0.00000001
    kernel_optimize_noise: "false"
    kernel_sigma_sq: 1.0
    kernel_l: 0.2
    kernel_squared_exp_ard_k: 4
    acqui_gpucb_delta: 0.5
    acqui_ucb_alpha: 3.0
    acqui_ei_jitter: 0
    acquisition_function: "UCB"
    gaussian_step_size: 0.3
    covrate: 0.4
    mutrate: 0.6
  meta:
    robot_size: 16
    run_analytics: "false"
    n_learning_iterations: 30
    n_cooldown_iterations: 0
    reset_robot_position: "false"
    evaluation_rate: 30
    output_directory: "output/cpg_boea/main_1593421633/0/1593421682.63/"
    verbose: 1
    startup_time: 0
