id: robot_1030
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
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
          id: '3'
          type: ActiveHinge
          orientation: 90
          params:
            blue: 0
            green: 0
            red: 0.7
          children:
            1:
              id: '4'
              type: ActiveHinge
              orientation: 270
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
                          orientation: 270
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
                          children:
                            1:
                              id: '8'
                              type: ActiveHinge
                              orientation: 90
                              params:
                                blue: 0
                                green: 0
                                red: 0.7
                              children:
                                1:
                                  id: '9'
                                  type: ActiveHinge
                                  orientation: 270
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
      part_id: '3'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '4'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '5'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '6'
      type: Oscillator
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
  params:
    node1:
      amplitude: 9.603754269921057
      period: 4.769822284370107
      phase_offset: 6.41527324262613
    node2:
      amplitude: 2.661867186560091
      period: 7.331465042917651
      phase_offset: 5.264754819460677
    node3:
      amplitude: 6.372185633234572
      period: 4.343321984065065
      phase_offset: 9.793189541498537
    node4:
      amplitude: 4.9734179029185
      period: 4.051669701465847
      phase_offset: 9.316113918923856
    node5:
      amplitude: 8.888261164383131
      period: 9.151618282717369
      phase_offset: 3.0106975894329766
    node6:
      amplitude: 3.9549057404143744
      period: 9.904790371635315
      phase_offset: 5.934020381862696
    node7:
      amplitude: 8.888261164383131
      period: 9.151618282717369
      phase_offset: 3.0106975894329766
    node8:
      amplitude: 2.5561380100983024
      period: 9.584401392889504
      phase_offset: 5.492417466486039
