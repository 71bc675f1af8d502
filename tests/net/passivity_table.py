# The table of tests/net/passivity_study.sh: one row per run folder given on the command line.
# "port energy" is the master port energy recomputed from log.csv, -sum f_h(k-1).(x(k)-x(k-1)),
# so it exists for runs with passivity off too (< 0: the loop gave the operator energy).
# f_h ripple: RMS of the rendered force minus its 50 ms moving average. Needs numpy.
import numpy as np, sys, json
print("| run | outcome | peak f_e,z (N) | max \\|f_e\\| (N) | port energy min (J) | E_obs min (J) | E_diss (J) | f_h ripple RMS (N) | hw RMS (mm) |")
print("|---|---|---|---|---|---|---|---|---|")
for d in sys.argv[1:]:
    a = np.genfromtxt(d + '/log.csv', delimiter=',', names=True)
    m = json.load(open(d + '/metrics.json'))
    x = np.stack([a['stylus_x'], a['stylus_y'], a['stylus_z']], 1)
    f = np.stack([a['f_h_x'], a['f_h_y'], a['f_h_z']], 1)
    de = -np.einsum('ij,ij->i', f[:-1], np.diff(x, axis=0))
    E = np.concatenate([[0], np.cumsum(de)])
    k = np.ones(50) / 50
    rip = f - np.stack([np.convolve(f[:, j], k, 'same') for j in range(3)], 1)
    fe = np.sqrt(a['f_e_x']**2 + a['f_e_y']**2 + a['f_e_z']**2)
    eo = f"{m['passivity_min_E_obs_J']:.2g}" if 'passivity_min_E_obs_J' in m else "–"
    ed = f"{m['passivity_E_diss_J']:.3g}" if 'passivity_E_diss_J' in m else "–"
    print(f"| {d.split('/')[-1]} | {m['outcome']} | {m['peak_force_N']:.1f} | {fe.max():.1f} | {E.min():.3g} | {eo} | {ed} | {np.sqrt((rip**2).sum(1).mean()):.3f} | {1000*m.get('hw_rms_distance_m', float('nan')):.2f} |")
