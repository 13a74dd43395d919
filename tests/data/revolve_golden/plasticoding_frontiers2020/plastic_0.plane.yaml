id: robot_2013
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    1:
      id: '3'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        3:
          id: '4'
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0.58
            green: 0.08
            red: 1
    2:
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
      children:
        1:
          id: '6'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            1:
              id: '7'
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0.58
                green: 0.08
                red: 1
              children:
                1:
                  id: '8'
                  type: ActiveHinge
                  orientation: 0
                  params:
                    blue: 0.58
                    green: 0.08
                    red: 1
                  children:
                    1:
                      id: '9'
                      type: ActiveHinge
                      orientation: 0
                      params:
                        blue: 0.58
                        green: 0.08
                        red: 1
                      children:
                        1:
                          id: '10'
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
                          children:
                            1:
                              id: '11'
                              type: ActiveHinge
                              orientation: 90
                              params:
                                blue: 0
                                green: 0
                                red: 0.7
                              children:
                                1:
                                  id: '12'
                                  type: ActiveHinge
                                  orientation: 270
                                  params:
                                    blue: 0.58
                                    green: 0.08
                                    red: 1
                                  children:
                                    1:
                                      id: '13'
                                      type: ActiveHinge
                                      orientation: 0
                                      params:
                                        blue: 0.58
                                        green: 0.08
                                        red: 1
                                      children:
                                        1:
                                          id: '14'
                                          type: ActiveHinge
                                          orientation: 0
                                          params:
                                            blue: 0.58
                                            green: 0.08
                                            red: 1
                                          children:
                                            1:
                                              id: '15'
                                              type: ActiveHinge
                                              orientation: 90
                                              params:
                                                blue: 0
                                                green: 0
                                                red: 0.7
                                              children:
                                                1:
                                                  id: '16'
                                                  type: ActiveHinge
                                                  orientation: 0
                                                  params:
                                                    blue: 0
                                                    green: 0
                                                    red: 0.7
                                                  children:
                                                    1:
                                                      id: '17'
                                                      type: ActiveHinge
                                                      orientation: 0
                                                      params:
                                                        blue: 0
                                                        green: 0
                                                        red: 0.7
                                                      children:
                                                        1:
                                                          id: '18'
                                                          type: ActiveHinge
                                                          orientation: 0
                                                          params:
                                                            blue: 0
                                                            green: 0
                                                            red: 0.7
                                                          children:
                                                            1:
                                                              id: '19'
                                                              type: ActiveHinge
                                                              orientation: 0
                                                              params:
                                                                blue: 0
                                                                green: 0
                                                                red: 0.7
                                                              children:
                                                                1:
                                                                  id: '20'
                                                                  type: ActiveHinge
                                                                  orientation: 270
                                                                  params:
                                                                    blue: 0.58
                                                                    green: 0.08
                                                                    red: 1
                                                                  children:
                                                                    1:
                                                                      id: '21'
                                                                      type: ActiveHinge
                                                                      orientation: 0
                                                                      params:
                                                                        blue: 0.58
                                                                        green: 0.08
                                                                        red: 1
                                                                      children:
                                                                        1:
                                                                          id: '22'
                                                                          type: ActiveHinge
                                                                          orientation: 0
                                                                          params:
                                                                            blue: 0.58
                                                                            green: 0.08
                                                                            red: 1
                                                                          children:
                                                                            1:
                                                                              id: '23'
                                                                              type: ActiveHinge
                                                                              orientation: 0
                                                                              params:
                                                                                blue: 0.58
                                                                                green: 0.08
                                                                                red: 1
                                                                              children:
                                                                                1:
                                                                                  id: '24'
                                                                                  type: ActiveHinge
                                                                                  orientation: 0
                                                                                  params:
                                                                                    blue: 0.58
                                                                                    green: 0.08
                                                                                    red: 1
                                                                                  children:
                                                                                    1:
                                                                                      id: '25'
                                                                                      type: ActiveHinge
                                                                                      orientation: 90
                                                                                      params:
                                                                                        blue: 0
                                                                                        green: 0
                                                                                        red: 0.7
                                                                                      children:
                                                                                        1:
                                                                                          id: '26'
                                                                                          type: ActiveHinge
                                                                                          orientation: 0
                                                                                          params:
                                                                                            blue: 0
                                                                                            green: 0
                                                                                            red: 0.7
                                                                                          children:
                                                                                            1:
                                                                                              id: '27'
                                                                                              type: ActiveHinge
                                                                                              orientation: 270
                                                                                              params:
                                                                                                blue: 0.58
                                                                                                green: 0.08
                                                                                                red: 1
                                                                                              children:
                                                                                                1:
                                                                                                  id: '28'
                                                                                                  type: FixedBrick
                                                                                                  orientation: 0
                                                                                                  params:
                                                                                                    blue: 1
                                                                                                    green: 0
                                                                                                    red: 0
                                                                                                  children:
                                                                                                    2:
                                                                                                      id: 28s2
                                                                                                      type: TouchSensor
                                                                                                      orientation: 0
                                                                                                      params:
                                                                                                        blue: 0.7
                                                                                                        green: 0.7
                                                                                                        red: 0.7
                                                                                                    3:
                                                                                                      id: 28s3
                                                                                                      type: TouchSensor
                                                                                                      orientation: 0
                                                                                                      params:
                                                                                                        blue: 0.7
                                                                                                        green: 0.7
                                                                                                        red: 0.7
            2:
              id: 6s2
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
            3:
              id: 6s3
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
    3:
      id: '5'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: output
      part_id: '2'
      type: Oscillator
    node2:
      id: node2
      layer: output
      part_id: '4'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '5'
      type: Oscillator
    node4:
      id: node4
      layer: input
      part_id: 6s2
      type: Input
    node5:
      id: node5
      layer: input
      part_id: 6s3
      type: Input
    node6:
      id: node6
      layer: output
      part_id: '7'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '8'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '9'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '10'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '11'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '12'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '13'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '14'
      type: Oscillator
    node14:
      id: node14
      layer: output
      part_id: '15'
      type: Oscillator
    node15:
      id: node15
      layer: output
      part_id: '16'
      type: Oscillator
    node16:
      id: node16
      layer: output
      part_id: '17'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '18'
      type: Oscillator
    node18:
      id: node18
      layer: output
      part_id: '19'
      type: Oscillator
    node19:
      id: node19
      layer: output
      part_id: '20'
      type: Oscillator
    node20:
      id: node20
      layer: output
      part_id: '21'
      type: Oscillator
    node21:
      id: node21
      layer: output
      part_id: '22'
      type: Oscillator
    node22:
      id: node22
      layer: output
      part_id: '23'
      type: Oscillator
    node23:
      id: node23
      layer: output
      part_id: '24'
      type: Oscillator
    node24:
      id: node24
      layer: output
      part_id: '25'
      type: Oscillator
    node25:
      id: node25
      layer: output
      part_id: '26'
      type: Oscillator
    node26:
      id: node26
      layer: output
      part_id: '27'
      type: Oscillator
    node27:
      id: node27
      layer: input
      part_id: 28s2
      type: Input
    node28:
      id: node28
      layer: input
      part_id: 28s3
      type: Input
    node-core1:
      id: node-core1
      layer: input
      part_id: '1'
      type: Input
    node-core2:
      id: node-core2
      layer: input
      part_id: '1'
      type: Input
    node-core3:
      id: node-core3
      layer: input
      part_id: '1'
      type: Input
    node-core4:
      id: node-core4
      layer: input
      part_id: '1'
      type: Input
    node-core5:
      id: node-core5
      layer: input
      part_id: '1'
      type: Input
    node-core6:
      id: node-core6
      layer: input
      part_id: '1'
      type: Input
  connections:
  - dst: node1
    src: node4
    weight: 1
  - dst: node2
    src: node4
    weight: 1
  - dst: node3
    src: node4
    weight: -0.0011870348997371494
  - dst: node2
    src: node5
    weight: -0.3487562091424308
  - dst: node1
    src: node1
    weight: 0.19844986304266343
  - dst: node6
    src: node4
    weight: -0.1349552508434657
  - dst: node6
    src: node6
    weight: 0.4788370923804466
  - dst: node2
    src: node2
    weight: 0.30563424085426005
  - dst: node7
    src: node4
    weight: 0.5154285307983808
  - dst: node8
    src: node4
    weight: -0.7050347312626426
  - dst: node9
    src: node4
    weight: -0.1349552508434657
  - dst: node10
    src: node4
    weight: -0.4890929731431146
  - dst: node11
    src: node4
    weight: -0.6566810426758274
  - dst: node12
    src: node4
    weight: 0.7802519840576321
  - dst: node13
    src: node4
    weight: -0.6566810426758274
  - dst: node14
    src: node4
    weight: -0.9043075257903146
  - dst: node14
    src: node14
    weight: -0.6161761263864902
  - dst: node15
    src: node4
    weight: 0.5030535389315531
  - dst: node16
    src: node4
    weight: -0.9043075257903146
  - dst: node16
    src: node16
    weight: -0.6161761263864902
  - dst: node17
    src: node4
    weight: 0.5030535389315531
  - dst: node18
    src: node4
    weight: 0.11008343604168314
  - dst: node19
    src: node4
    weight: -0.6566810426758274
  - dst: node20
    src: node4
    weight: -0.6566810426758274
  - dst: node21
    src: node4
    weight: -0.03054054055434552
  - dst: node22
    src: node4
    weight: -0.7050347312626426
  - dst: node23
    src: node4
    weight: -0.1349552508434657
  - dst: node24
    src: node4
    weight: -0.4890929731431146
  - dst: node24
    src: node24
    weight: 0.4788370923804466
  - dst: node25
    src: node4
    weight: 0.11008343604168314
  - dst: node26
    src: node4
    weight: -0.6566810426758274
  - dst: node2
    src: node27
    weight: 1
  - dst: node2
    src: node28
    weight: -0.3487562091424308
  params:
    node1:
      amplitude: 10
      period: 2.1651168009183066
      phase_offset: 9.251117205427713
    node2:
      amplitude: 7.670045590493334
      period: 1
      phase_offset: 3.52279269136532
    node3:
      amplitude: 9.818360960905075
      period: 4.903054661112332
      phase_offset: 1.1013592793730975
    node6:
      amplitude: 1.420605695466851
      period: 5.3827760353206555
      phase_offset: 1.2970977255921898
    node7:
      amplitude: 7.553433170875183
      period: 4.692315730020084
      phase_offset: 2.039533800201691
    node8:
      amplitude: 1.9071346130092652
      period: 10
      phase_offset: 3.1360136956241633
    node9:
      amplitude: 1.420605695466851
      period: 5.3827760353206555
      phase_offset: 1.2970977255921898
    node10:
      amplitude: 4.381201856212822
      period: 8.404926950911882
      phase_offset: 6.363892177773334
    node11:
      amplitude: 8.814352133139096
      period: 1.4526076528636733
      phase_offset: 3.52279269136532
    node12:
      amplitude: 8.889763178457292
      period: 1.4526076528636733
      phase_offset: 3.52279269136532
    node13:
      amplitude: 8.814352133139096
      period: 1.4526076528636733
      phase_offset: 3.52279269136532
    node14:
      amplitude: 3.993687484029738
      period: 9.191586112415044
      phase_offset: 6.534008006928745
    node15:
      amplitude: 4.877153087375821
      period: 9.08412376269968
      phase_offset: 6.01297756812984
    node16:
      amplitude: 3.993687484029738
      period: 9.191586112415044
      phase_offset: 6.534008006928745
    node17:
      amplitude: 4.877153087375821
      period: 9.08412376269968
      phase_offset: 6.01297756812984
    node18:
      amplitude: 10
      period: 9.269209690540613
      phase_offset: 9.612034487549254
    node19:
      amplitude: 8.814352133139096
      period: 1.4526076528636733
      phase_offset: 3.52279269136532
    node20:
      amplitude: 8.889763178457292
      period: 1.7676624799944216
      phase_offset: 3.52279269136532
    node21:
      amplitude: 8.814352133139096
      period: 1.4526076528636733
      phase_offset: 3.52279269136532
    node22:
      amplitude: 1.9071346130092652
      period: 10
      phase_offset: 3.1360136956241633
    node23:
      amplitude: 1.420605695466851
      period: 5.3827760353206555
      phase_offset: 1.2970977255921898
    node24:
      amplitude: 2.93992839626553
      period: 8.404926950911882
      phase_offset: 6.363892177773334
    node25:
      amplitude: 10
      period: 9.269209690540613
      phase_offset: 9.612034487549254
    node26:
      amplitude: 8.814352133139096
      period: 1.4526076528636733
      phase_offset: 3.52279269136532
