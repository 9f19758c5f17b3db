vessels:
  - name: U-tank ship (paper 3.1)
    system: I
    displacement: 936 t
    KG: 3.69
    KM: 4.42
    roll_inertia: 12655
    roll_period: 8.63
    wave_moment: 163
    absorber_mass: 28.8
    absorber_KG: 1.56
    roll_damping_ratio: 0.05
