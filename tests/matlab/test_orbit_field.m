function test_orbit_field()
%TEST_ORBIT_FIELD  dipole_orbit_field against dipole-csv with the same flags, bit for bit
%   (both read as doubles: the app's .npy output, no text in between).
env = dipole_test_env();
cases = {
  % flags, opts, rate
  '--samples 3000 --dt 0.7', struct('samples', 3000, 'dt', 0.7)
  ['--n 3 --inclination-deg 51.6 --altitude-km 420 --raan-deg 30 --arg-lat-deg -15 ' ...
   '--gmst-deg 100 --pole-lon-deg -72.5 --tilt-deg 9.4 --frame eci --rate --samples 700 ' ...
   '--dt 3 --t0 -1000'], ...
  struct('n', 3, 'inclination_deg', 51.6, 'altitude_km', 420, 'raan_deg', 30, ...
         'arg_lat_deg', -15, 'gmst_deg', 100, 'pole_lon_deg', -72.5, 'tilt_deg', 9.4, ...
         'frame', 'eci', 'rate', true, 'samples', 700, 'dt', 3, 't0', -1000)
  '--r0-km 7000 --moment 8e15 --mu 3.986e14 --earth-rate 7.2921e-5 --frame ecef --rate --samples 500 --dt 7', ...
  struct('r0_km', 7000, 'moment', 8e15, 'mu', 3.986e14, 'earth_rate', 7.2921e-5, ...
         'frame', 'ecef', 'rate', true, 'samples', 500, 'dt', 7)
  '--model igrf --epoch 2027.5 --frame ecef --rate --samples 300 --dt 11', ...
  struct('model', 'igrf', 'epoch', 2027.5, 'frame', 'ecef', 'rate', true, 'samples', 300, 'dt', 11)
  '--model wmm --max-degree 6 --samples 300 --dt 13', ...
  struct('model', 'wmm', 'max_degree', 6, 'samples', 300, 'dt', 13)
  '--epoch 2026 --samples 200 --dt 29', struct('epoch', 2026, 'samples', 200, 'dt', 29)
};
for c = 1:size(cases, 1)
  flags = cases{c, 1};
  opts = cases{c, 2};
  file = fullfile(env.tmp, sprintf('c%d.npy', c));
  run_app(sprintf('"%s" %s --format npy -o "%s"', env.csv, flags, file));
  app = read_npy_records(file);
  names = fieldnames(app);
  rate = isfield(opts, 'rate') && opts.rate;
  if rate
    [H, H0, dH] = dipole_orbit_field([], opts);
  else
    [H, H0] = dipole_orbit_field([], opts);
  end
  assert_same_bits(H, [app.(names{2}) app.(names{3}) app.(names{4})], [flags ': H']);
  assert_same_bits(H0, [app.(names{5}) app.(names{6}) app.(names{7})], [flags ': H0']);
  if rate
    assert_same_bits(dH, [app.(names{8}) app.(names{9}) app.(names{10})], [flags ': dH/dt']);
  end
  % The same times given as t (the app's t_s column): the same rows.
  grid_opts = rmfield(opts, intersect(fieldnames(opts), {'samples', 'dt', 't0'}));
  H_t = dipole_orbit_field(app.t_s, grid_opts);
  assert_same_bits(H_t, H, [flags ': H at t = t_s']);
end
% The report's run as the report meant it: 54000 samples, t = k * 0.1 s (E5, E6).
file = fullfile(env.tmp, 'report.npy');
run_app(sprintf('"%s" --format npy -o "%s"', env.csv, file));
app = read_npy_records(file);
[H, H0] = dipole_orbit_field((0:53999)' * 0.1);
assert_same_bits(H, [app.Hx_T app.Hy_T app.Hz_T], 'report run: H');
assert_same_bits(H0, [app.Hx0 app.Hy0 app.Hz0], 'report run: H0');
% Any shape of t: read in column order, N x 3 out.
t = reshape(app.t_s(1:24), 2, 3, 4);
assert_same_bits(dipole_orbit_field(t), H(1:24, :), 'a 2x3x4 t');
assert_same_bits(dipole_orbit_field(app.t_s(1:24)'), H(1:24, :), 'a row t');
if ~isequal(size(dipole_orbit_field(zeros(0, 1))), [0 3])
  error('dipole:test', 'an empty t: not 0 x 3');
end
confirm_rmdir(env.tmp);
disp('test_orbit_field: passed');
end

function confirm_rmdir(d)
confirm_recursive_rmdir(false, 'local');
rmdir(d, 's');
end
