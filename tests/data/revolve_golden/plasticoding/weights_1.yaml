id: robot_1028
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
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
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
            2:
              id: '4'
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0.58
                green: 0.08
                red: 1
              children:
                1:
                  id: '5'
                  type: ActiveHinge
                  orientation: 0
                  params:
                    blue: 0.58
                    green: 0.08
                    red: 1
                  children:
                    1:
                      id: '6'
                      type: ActiveHinge
                      orientation: 90
                      params:
                        blue: 0
                        green: 0
                        red: 0.7
                      children:
                        1:
                          id: '7'
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0
                            green: 0
                            red: 0.7
                          children:
                            1:
                              id: '8'
                              type: ActiveHinge
                              orientation: 270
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
                                          orientation: 0
                                          params:
                                            blue: 0.58
                                            green: 0.08
                                            red: 1
                                          children:
                                            1:
                                              id: '12'
                                              type: ActiveHinge
                                              orientation: 90
                                              params:
                                                blue: 0
                                                green: 0
                                                red: 0.7
                                              children:
                                                1:
                                                  id: '13'
                                                  type: ActiveHinge
                                                  orientation: 0
                                                  params:
                                                    blue: 0
                                                    green: 0
                                                    red: 0.7
                                                  children:
                                                    1:
                                                      id: '14'
                                                      type: FixedBrick
                                                      orientation: 270
                                                      params:
                                                        blue: 1
                                                        green: 0
                                                        red: 0
                                                      children:
                                                        3:
                                                          id: '15'
                                                          type: FixedBrick
                                                          orientation: 0
                                                          params:
                                                            blue: 1
                                                            green: 0
                                                            red: 0
                                                          children:
                                                            2:
                                                              id: '16'
                                                              type: FixedBrick
                                                              orientation: 0
                                                              params:
                                                                blue: 1
                                                                green: 0
                                                                red: 0
                                                            3:
                                                              id: '17'
                                                              type: FixedBrick
                                                              orientation: 0
                                                              params:
                                                                blue: 1
                                                                green: 0
                                                                red: 0
                                                              children:
                                                                2:
                                                                  id: '18'
                                                                  type: FixedBrick
                                                                  orientation: 0
                                                                  params:
                                                                    blue: 1
                                                                    green: 0
                                                                    red: 0
                                                                  children:
                                                                    2:
                                                                      id: '19'
                                                                      type: FixedBrick
                                                                      orientation: 0
                                                                      params:
                                                                        blue: 1
                                                                        green: 0
                                                                        red: 0
                                                                      children:
                                                                        1:
                                                                          id: '22'
                                                                          type: ActiveHinge
                                                                          orientation: 90
                                                                          params:
                                                                            blue: 0
                                                                            green: 0
                                                                            red: 0.7
                                                                        3:
                                                                          id: '20'
                                                                          type: FixedBrick
                                                                          orientation: 0
                                                                          params:
                                                                            blue: 1
                                                                            green: 0
                                                                            red: 0
                                                                          children:
                                                                            1:
                                                                              id: 20s1
                                                                              type: TouchSensor
                                                                              orientation: 0
                                                                              params:
                                                                                blue: 0.7
                                                                                green: 0.7
                                                                                red: 0.7
                                                                            2:
                                                                              id: '21'
                                                                              type: FixedBrick
                                                                              orientation: 0
                                                                              params:
                                                                                blue: 1
                                                                                green: 0
                                                                                red: 0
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
      layer: output
      part_id: '6'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '7'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '8'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '9'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '10'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '11'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '12'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '13'
      type: Oscillator
    node12:
      id: node12
      layer: input
      part_id: 20s1
      type: Input
    node13:
      id: node13
      layer: output
      part_id: '22'
      type: Oscillator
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
    src: node12
    weight: -0.37222949772367353
  - dst: node2
    src: node12
    weight: 0.525212874144634
  - dst: node3
    src: node12
    weight: 0.010988726553524564
  - dst: node4
    src: node12
    weight: 0.49443788235602537
  - dst: node5
    src: node12
    weight: 1.6330567434959304
  - dst: node6
    src: node12
    weight: 0.525212874144634
  - dst: node7
    src: node12
    weight: 0.010988726553524564
  - dst: node8
    src: node12
    weight: 0.525212874144634
  - dst: node9
    src: node12
    weight: 0.010988726553524564
  - dst: node10
    src: node12
    weight: 0.49443788235602537
  - dst: node11
    src: node12
    weight: 1.6083712221874529
  - dst: node2
    src: node2
    weight: 0.905372852880937
  - dst: node13
    src: node12
    weight: -0.3830572602292213
  - dst: node1
    src: node1
    weight: 0.15413760953745625
  params:
    node1:
      amplitude: 4.8762954882302
      period: 2.5398983024498345
      phase_offset: 1.1739914751219291
    node2:
      amplitude: 5.138467983199655
      period: 2.4590361576421085
      phase_offset: 3.4572110172165145
    node3:
      amplitude: 3.9239496605661994
      period: 3.369489615825516
      phase_offset: 2.533729405409984
    node4:
      amplitude: 5.759013312697688
      period: 3.2158111985351887
      phase_offset: 5.140443677427699
    node5:
      amplitude: 7.474879763021785
      period: 5.629047485419828
      phase_offset: 7.766942486183711
    node6:
      amplitude: 5.138467983199655
      period: 2.4590361576421085
      phase_offset: 3.4572110172165145
    node7:
      amplitude: 4.583123610553306
      period: 3.311611309652667
      phase_offset: 3.2584712509159566
    node8:
      amplitude: 5.138467983199655
      period: 2.4590361576421085
      phase_offset: 3.4572110172165145
    node9:
      amplitude: 3.9239496605661994
      period: 3.369489615825516
      phase_offset: 3.2584712509159566
    node10:
      amplitude: 5.759013312697688
      period: 3.2736895047080377
      phase_offset: 4.4157018319217265
    node11:
      amplitude: 5.759013312697688
      period: 3.3315678108808866
      phase_offset: 10
    node13:
      amplitude: 8.802894249052734
      period: 9.530985419033396
      phase_offset: 8.153102769769646
