---
id: example_gecko
body:
  id          : Core
  type        : Core
  params:
    red: 0.07
    green: 0.74
    blue: 0.33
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
            red: 0.07
            green: 0.74
            blue: 0.33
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
            red: 0.07
            green: 0.74
            blue: 0.33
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
            red: 0.07
            green: 0.74
            blue: 0.33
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
                    red: 0.07
                    green: 0.74
                    blue: 0.33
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
                            red: 0.07
                            green: 0.74
                            blue: 0.33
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
                            red: 0.07
                            green: 0.74
                            blue: 0.33
                          orientation : 0
brain:
  type: rlpower-splines
