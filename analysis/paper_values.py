"""The paper's published best performances (mean, 95% CI half-width), from its tables
(Tables 2-5 of the LaTeX source). Grid world, mazes and HFO in percent; predator-prey
in steps survived."""

DOMAINS = ["gridworld", "point_maze", "directional_point_maze", "ant_maze", "hfo",
           "predator_prey"]

PAPER = {
    "sota": {
        "friction_sampling": [(94.4, 3.9), (99.7, 0.4), (97.8, 1.2), (95.1, 1.4), (75.8, 1.4), (249.8, 8.5)],
        "exponential": [(77.5, 10.1), (97.5, 1.7), (79.3, 2.9), (92.0, 2.0), (62.0, 7.9), (239.3, 7.9)],
        # HTS-CR's own report of itself: its best score, our best-score row
        "hts_cr_best_score": [(92.4, 4.3), (79.3, 3.0), (79.3, 2.0), (78.3, 2.0), (50.8, 7.0), (230.4, 5.2)],
        "rcg": [(66.8, 13.3), (90.8, 3.7), (90.8, 4.5), (88.2, 4.0), None, None],
    },
    "formulations": {
        "friction_speed": [(89.4, 6.0), (100.0, 0.0), (98.5, 0.6), (95.0, 1.5), (65.7, 6.1), (216.8, 13.3)],
        "friction_sampling": [(94.4, 3.9), (99.7, 0.4), (97.8, 1.2), (95.1, 1.4), (75.8, 1.4), (249.8, 8.5)],
        "friction_monotonic": [(94.0, 3.6), (99.1, 0.7), (98.2, 0.7), (94.6, 1.0), (68.0, 5.0), (238.2, 15.6)],
    },
    "multiprocessing": {
        "friction_sampling": [(94.4, 3.9), (99.7, 0.4), (97.8, 1.2), (95.0, 1.4), None, (249.8, 8.5)],
        "friction_sampling_w1": [(74.6, 11.5), (99.4, 0.5), (97.6, 2.0), (95.0, 1.4), None, (239.6, 10.2)],
        "exponential": [(77.5, 10.1), (97.5, 1.7), (79.3, 2.9), (92.0, 2.0), None, (239.3, 7.9)],
        "exponential_w1": [(88.9, 7.8), (75.3, 1.0), (51.6, 1.5), (91.0, 2.5), None, (224.2, 8.3)],
    },
    "noise": {
        "friction_sampling": [(94.4, 3.9), (99.7, 0.4), (97.8, 1.2), (95.1, 1.4), (75.8, 1.4), (249.8, 8.5)],
        "friction_sampling_noise-local": [(92.5, 5.4), (100.0, 0.0), (98.6, 0.7), (94.3, 1.3), (75.2, 3.6), (225.7, 14.0)],
        "friction_sampling_noise-global": [(94.8, 4.3), (99.8, 0.2), (98.0, 1.0), (94.6, 1.0), (67.0, 7.2), (218.9, 14.1)],
        "friction_sampling_noise-random": [(77.4, 10.8), (97.9, 1.3), (99.2, 0.4), (93.1, 1.4), (21.6, 9.6), (181.0, 38.0)],
    },
}


def paper_value(table: str, method: str, domain: str):
    row = PAPER.get(table, {}).get(method)
    if row is None or domain not in DOMAINS:
        return None
    return row[DOMAINS.index(domain)]
