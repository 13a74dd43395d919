---
id: example_gecko17
body:
  id          : Core
  type        : Core
  params:
    red: 0.04
    green: 0.26
    blue: 0.72
  children    :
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
            green: 0.26
            blue: 0.72
          orientation : 0
          children    :
            1:
              id          : Leg001Joint
              type        : ActiveHinge
              params:
                red: 0.98
                green: 0.98
                blue: 0.98
              orientation : 90
              children    :
                1:
                  id          : Leg001
                  type        : FixedBrick
                  params:
                    red: 0.04
                    green: 0.26
                    blue: 0.72
                  orientation : -90
                  children    :
                    1:
                      id          : Leg002Joint
                      type        : ActiveHinge
                      params:
                        red: 0.98
                        green: 0.98
                        blue: 0.98
                      orientation : 0
                      children    :
                        1:
                          id          : Leg002
                          type        : FixedBrick
                          params:
                            red: 0.04
                            green: 0.26
                            blue: 0.72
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
          slot        : 0
          id          : Leg01
          type        : FixedBrick
          params:
            red: 0.04
            green: 0.26
            blue: 0.72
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
                  id          : Leg011
                  type        : FixedBrick
                  params:
                    red: 0.04
                    green: 0.26
                    blue: 0.72
                  orientation : -90
                  children    :
                    1:
                      id          : Leg012Joint
                      type        : ActiveHinge
                      params:
                        red: 0.98
                        green: 0.98
                        blue: 0.98
                      orientation : 0
                      children    :
                        1:
                          id          : Leg012
                          type        : FixedBrick
                          params:
                            red: 0.04
                            green: 0.26
                            blue: 0.72
                          orientation : 0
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
            green: 0.26
            blue: 0.72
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
              orientation : 0
              children    :
                1:
                  slot        : 0
                  id          : Body1
                  type        : FixedBrick
                  params:
                    red: 0.04
                    green: 0.26
                    blue: 0.72
                  orientation : 0
                  children    :
                    1:
                      slot        : 0
                      id          : BodyJoint2
                      type        : ActiveHinge
                      params:
                        red: 0.98
                        green: 0.98
                        blue: 0.98
                      orientation : 90
                      children    :
                        1:
                          slot        : 0
                          id          : Body2
                          type        : FixedBrick
                          params:
                            red: 0.04
                            green: 0.26
                            blue: 0.72
                          orientation : -90
                          children    :
                            1:
                              id          : BodyJoint3
                              type        : ActiveHinge
                              params:
                                red: 0.98
                                green: 0.98
                                blue: 0.98
                              orientation : 0
                              children    :
                                1:
                                  slot        : 0
                                  id          : Body3
                                  type        : FixedBrick
                                  params:
                                    red: 0.04
                                    green: 0.26
                                    blue: 0.72
                                  orientation : 0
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
                                            green: 0.26
                                            blue: 0.72
                                          orientation : 0
                                          children    :
                                            1:
                                              id          : Leg101Joint
                                              type        : ActiveHinge
                                              params:
                                                red: 0.98
                                                green: 0.98
                                                blue: 0.98
                                              orientation : 90
                                              children    :
                                                1:
                                                  id          : Leg101
                                                  type        : FixedBrick
                                                  params:
                                                    red: 0.04
                                                    green: 0.26
                                                    blue: 0.72
                                                  orientation : -90
                                                  children    :
                                                    1:
                                                      id          : Leg102Joint
                                                      type        : ActiveHinge
                                                      params:
                                                        red: 0.98
                                                        green: 0.98
                                                        blue: 0.98
                                                      orientation : 0
                                                      children    :
                                                        1:
                                                          id          : Leg102
                                                          type        : FixedBrick
                                                          params:
                                                            red: 0.04
                                                            green: 0.26
                                                            blue: 0.72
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
                                            green: 0.26
                                            blue: 0.72
                                          orientation : 0
                                          children    :
                                            1:
                                              id          : Leg111Joint
                                              type        : ActiveHinge
                                              params:
                                                red: 0.98
                                                green: 0.98
                                                blue: 0.98
                                              orientation : 90
                                              children    :
                                                1:
                                                  id          : Leg111
                                                  type        : FixedBrick
                                                  params:
                                                    red: 0.04
                                                    green: 0.26
                                                    blue: 0.72
                                                  orientation : -90
                                                  children    :
                                                    1:
                                                      id          : Leg112Joint
                                                      type        : ActiveHinge
                                                      params:
                                                        red: 0.98
                                                        green: 0.98
                                                        blue: 0.98
                                                      orientation : 0
                                                      children    :
                                                        1:
                                                          id          : Leg112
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
    signal_factor_all: 1.5
    signal_factor_mid: 2.5
    signal_factor_left_right: 2.5
    range_lb: -1.0
    range_ub: 1.0
    init_neuron_state: 0.5
  learner:
    n_init_samples: 20
    init_method: "LHS"
    kernel_noise: 0.00000001
    kernel_optimize_noise: "false"
    kernel_sigma_sq: 0.001
    kernel_l: 0.1
    kernel_squared_exp_ard_k: 4
    acqui_gpucb_delta: 0.1
    acqui_ucb_alpha: 0.5
    acqui_ei_jitter: 0
    acquisition_function: "GP_UCB"
  meta:
    run_analytics: "true"
    n_learning_iterations: 500
    n_cooldown_iterations: 0
    reset_robot_position: "true"
    evaluation_rate: 60
    output_directory: ""
    verbose: 1
    startup_time: 0