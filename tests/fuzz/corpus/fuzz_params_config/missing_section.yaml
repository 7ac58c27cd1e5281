fluid:
  type: MIL-PRF-5606
  air_content: 0.001
  air_ref_pressure_pa: 1e5
  polytropic_index: 1.4
  bulk_modulus_ref_pa: 1.45e9
  bulk_modulus_pressure_coef: 8
  bulk_modulus_temp_coef_1_k: 0.006
  bulk_modulus_ref_temp_k: 313.15
  wall_bulk_modulus_pa: 5e10
  thermal_expansion_1_k: 8e-4
  min_pressure_pa: 10000
