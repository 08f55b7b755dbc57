# Material table of the study (paper's Table 4). Units: k N/m, c_n N*s/m, sigma0 N/m, mu -, v_s m/s.
# split: train materials feed training; zero_shot materials (3, 6, 9) are never seen in training.
materials:
  - {name: material_1,  id: 1,  k: 1000.0,  c_n: 40.0,  sigma0: 80.0,  mu: 0.30, v_s: 0.0150, split: train}
  - {name: material_2,  id: 2,  k: 3000.0,  c_n: 70.0,  sigma0: 200.0, mu: 0.40, v_s: 0.0100, split: train}
  - {name: material_3,  id: 3,  k: 6000.0,  c_n: 110.0, sigma0: 350.0, mu: 0.50, v_s: 0.0070, split: zero_shot}
  - {name: material_4,  id: 4,  k: 10000.0, c_n: 150.0, sigma0: 500.0, mu: 0.60, v_s: 0.0040, split: train}
  - {name: material_5,  id: 5,  k: 15000.0, c_n: 200.0, sigma0: 700.0, mu: 0.80, v_s: 0.0020, split: train}
  - {name: material_6,  id: 6,  k: 2000.0,  c_n: 55.0,  sigma0: 140.0, mu: 0.35, v_s: 0.0125, split: zero_shot}
  - {name: material_7,  id: 7,  k: 4500.0,  c_n: 90.0,  sigma0: 275.0, mu: 0.45, v_s: 0.0085, split: train}
  - {name: material_8,  id: 8,  k: 8000.0,  c_n: 130.0, sigma0: 425.0, mu: 0.55, v_s: 0.0055, split: train}
  - {name: material_9,  id: 9,  k: 12000.0, c_n: 175.0, sigma0: 600.0, mu: 0.70, v_s: 0.0030, split: zero_shot}
  - {name: material_10, id: 10, k: 5000.0,  c_n: 100.0, sigma0: 300.0, mu: 0.48, v_s: 0.0080, split: train}
