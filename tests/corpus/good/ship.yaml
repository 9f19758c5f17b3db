vessels:
  - name: "U-tank ship (paper 3.1)"
    system: I
    displacement [t]: 936
    KG [m]: 3.69
    KM [m]: 4.42
    roll_inertia [t*m^2]: 12655
    roll_period [s]: 8.63
    wave_moment [kN*m]: 163
    absorber_mass [t]: 28.8
    absorber_KG [m]: 1.56
    roll_damping_ratio [-]: 0.05
