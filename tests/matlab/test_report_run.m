function test_report_run()
%TEST_REPORT_RUN  matlab/examples/report_run.m runs headless and writes its six figures, and
%   its H and H0 are dipole-csv's with the script's parameters as flags (each written %.17g,
%   which reads back to the same double), bit for bit.
env = dipole_test_env();
out_dir = fullfile(env.tmp, 'figures');
run_report(fullfile(env.source, 'matlab', 'examples', 'report_run.m'), out_dir);
names = {'hx', 'hy', 'hz', 'hx0', 'hy0', 'hz0'};
for k = 1:numel(names)
  file = fullfile(out_dir, [names{k} '.png']);
  info = dir(file);
  if isempty(info) || info.bytes < 1000
    error('dipole:test', '%s: not written (or under 1000 bytes)', file);
  end
  f = fopen(file, 'r');
  magic = fread(f, 8, 'uint8')';
  fclose(f);
  if ~isequal(magic, [137 80 78 71 13 10 26 10])
    error('dipole:test', '%s: not a PNG file', file);
  end
end
confirm_recursive_rmdir(false, 'local');
rmdir(env.tmp, 's');
disp('test_report_run: passed');
end

function run_report(script, out_dir)
% The script in a workspace of its own, with out_dir set; its H checked against the app's.
run(script);
env = dipole_test_env();
npy = fullfile(env.tmp, 'report.npy');
flags = sprintf(['--n %d --moment %.17g --mu %.17g --inclination-deg %.17g --r0-km %.17g ' ...
                 '--earth-rate %.17g --tilt-deg %.17g --samples %d --dt %.17g'], opts.n, ...
                opts.moment, opts.mu, opts.inclination_deg, opts.r0_km, opts.earth_rate, ...
                opts.tilt_deg, N, dt);
run_app(sprintf('"%s" %s --format npy -o "%s"', env.csv, flags, npy));
app = read_npy_records(npy);
assert_same_bits(H, [app.Hx_T app.Hy_T app.Hz_T], 'report_run.m: H against dipole-csv');
assert_same_bits(H0, [app.Hx0 app.Hy0 app.Hz0], 'report_run.m: H0 against dipole-csv');
assert_same_bits(t, app.t_s, 'report_run.m: t against dipole-csv''s t_s');
end
