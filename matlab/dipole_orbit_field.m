%DIPOLE_ORBIT_FIELD  The report's tilted-dipole field along a circular orbit, as dipole-csv.
%   [H, H0] = DIPOLE_ORBIT_FIELD(t) gives the field H [T] (N x 3) in the orbit frame (x along
%   the velocity, y the negative orbit normal, z toward nadir) and its unit vector H0 (eq. 4)
%   at the times t [s] (any shape, read in column order; N = numel(t)), for the report's case
%   n = 20, corrected as docs/differences-from-report.md says.
%
%   [H, H0] = DIPOLE_ORBIT_FIELD(t, opts) takes dipole-csv's flags as the fields of the struct
%   opts, in the flags' units (--r0-km X is opts.r0_km = X):
%     n, inclination_deg, r0_km, altitude_km, tilt_deg, moment [Wb m], mu [m^3/s^2],
%     earth_rate [rad/s], raan_deg, arg_lat_deg, gmst_deg, pole_lon_deg,
%     frame ('orbit', 'eci', 'ecef'), rate (true: a third output), model ('dipole', 'igrf',
%     'wmm'), epoch (decimal year), max_degree.
%   [H, H0, dH_dt] = DIPOLE_ORBIT_FIELD(t, opts) with opts.rate = true also gives dH/dt [T/s]
%   as dipole-csv --rate (seen in opts.frame).
%   [H, H0] = DIPOLE_ORBIT_FIELD([], opts) samples dipole-csv's own grid t0 + k dt,
%   k = 0 .. samples - 1, from opts.t0 [s], opts.dt [s], opts.samples (defaults 0, 0.1,
%   54000: the report's run).
%
%   The values are dipole-csv's with the same flags, bit for bit.
%
%   Errors (identifiers): dipole:badArgument, naming the argument or option (e.g.
%   'opts.r0_km: ... is out of range; allowed: ...').
%
%   Example:
%     [H, H0] = dipole_orbit_field((0:53999)' * 0.1);          % the report's run
%     plot((0:53999) * 0.1, H(:, 3) * 1e6); ylabel('H_z (\muT)');
%     [H, ~, dH] = dipole_orbit_field(0:10:5400, struct('inclination_deg', 51.6, ...
%                                     'altitude_km', 420, 'rate', true));
%
%   See also DIPOLE_FIELD, DIPOLE_TRACK, BUILD_DIPOLE.
