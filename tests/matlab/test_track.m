function test_track()
%TEST_TRACK  dipole_track against dipole-track: a TLE, a GP file and an ephemeris, each in
%   several frames and models, bit for bit (check_track).
env = dipole_test_env();
data = fullfile(env.source, 'tests', 'data');
sets = fullfile(data, 'tle_track_sets.tle');
text = strsplit(fileread(sets), "\n");
l1 = text{2};  % the ISS, 2008-09-20 (the file's first set)
l2 = text{3};
T = dipole_track('tle', l1, l2, struct('step', 60, 'stop', '2008-09-20T18:00:00Z'));
check_track(T, env, sprintf('--tle "%s" --step 60 --stop 2008-09-20T18:00:00Z', sets), 'tle itrf');
T = dipole_track('tle', l1, l2, struct('start', '2008-09-20T13:00:00.25Z', 'step', 7.5, ...
                 'stop', '2008-09-20T15:00:00Z', 'frame', 'ned', 'rate', true, ...
                 'dut1', 0.2, 'xp_arcsec', 0.1, 'yp_arcsec', 0.3));
check_track(T, env, sprintf(['--tle "%s" --start 2008-09-20T13:00:00.25Z --step 7.5 ' ...
            '--stop 2008-09-20T15:00:00Z --frame ned --rate --dut1 0.2 --xp-arcsec 0.1 ' ...
            '--yp-arcsec 0.3'], sets), 'tle ned rate');
T = dipole_track('tle', l1, l2, struct('step', 300, 'frame', 'orbit', 'model', 'dipole', 'rate', true));
check_track(T, env, sprintf('--tle "%s" --step 300 --frame orbit --model dipole --rate', sets), ...
            'tle orbit dipole');
T = dipole_track('tle', l1, l2, struct('step', 600, 'frame', 'gcrf', 'max_degree', 4));
check_track(T, env, sprintf('--tle "%s" --step 600 --frame gcrf --max-degree 4', sets), 'tle gcrf');
% A GP file (OMM KVN), one of its sets by catalogue number, WMM in TEME.
kvn = fullfile(data, 'gp_omm.kvn');
T = dipole_track('gp', kvn, struct('norad', 69991, 'step', 120, 'frame', 'teme', 'model', 'wmm'));
check_track(T, env, sprintf('--gp "%s" --norad 69991 --step 120 --frame teme --model wmm', kvn), ...
            'gp teme wmm');
% An ephemeris: a circular 500 km orbit in GCRF sampled every 60 s from 2026-06-01, its times
% with microseconds, written with %.17g (read back to the same doubles) for the app.
n = 120;
t = (0:n - 1)' * 60 + 0.123456;
w = sqrt(3.986004418e14 / 6878137^3);
inc = 97.4 * pi / 180;
r_km = 6878.137 * [cos(w * t), cos(inc) * sin(w * t), sin(inc) * sin(w * t)];
v_km_s = 6878.137 * w * [-sin(w * t), cos(inc) * cos(w * t), sin(inc) * cos(w * t)];
utc = cell(n, 1);
for k = 1:n
  s = t(k);
  utc{k} = sprintf('2026-06-01T%02d:%02d:%09.6fZ', floor(s / 3600), floor(mod(s, 3600) / 60), ...
                   mod(s, 60));
end
eph = fullfile(env.tmp, 'states.csv');
f = fopen(eph, 'w');
fprintf(f, 'utc,x_km,y_km,z_km,vx_km_s,vy_km_s,vz_km_s\n');
for k = 1:n
  fprintf(f, '%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n', utc{k}, r_km(k, :), v_km_s(k, :));
end
fclose(f);
T = dipole_track('ephemeris', utc, r_km, v_km_s, struct('frame', 'orbit', 'rate', true));
check_track(T, env, sprintf('--ephemeris "%s" --frame orbit --rate', eph), 'ephemeris orbit');
T = dipole_track('ephemeris', utc, r_km, v_km_s, struct('frame_in', 'itrf', 'frame', 'ned'));
check_track(T, env, sprintf('--ephemeris "%s" --ephemeris-frame itrf --frame ned', eph), ...
            'ephemeris itrf ned');
% Datenums for the times: the same instants where they are exact (whole seconds here).
dn = datenum(2026, 6, 1) + (0:9)' * 60 / 86400;
T1 = dipole_track('ephemeris', dn, r_km(1:10, :), v_km_s(1:10, :));
utc1 = cellstr(datestr(dn, 'yyyy-mm-ddTHH:MM:SS'));
T2 = dipole_track('ephemeris', strcat(utc1, 'Z'), r_km(1:10, :), v_km_s(1:10, :));
assert_same_bits(T1.B_T, T2.B_T, 'ephemeris: datenums against UTC text');
if ~isstruct(T)
  error('dipole:test', 'Octave has no table: a struct of columns expected');
end
confirm_recursive_rmdir(false, 'local');
rmdir(env.tmp, 's');
disp('test_track: passed');
end
