% OCTAVE_MEX  The MEX interface's speed in Octave (or MATLAB): the report's loop as written
% against dipole_orbit_field on the same times, and dipole_field on 1e6 points.
%   octave-cli --eval "addpath([pwd '/build/release/matlab']); run('bench/octave_mex.m')"
% Prints CPU times (cputime: the steadier figure on a shared machine) and wall times (tic/toc),
% the best of `repeats` runs for the MEX calls (one run of the loop: it takes tens of
% seconds). Numbers in the README ("From MATLAB and Octave").
repeats = 3;

% The report's listing (its appendix), as written: one step of the closed form per loop
% iteration, the six arrays grown element by element, N = 54000 steps at k = 1 .. N (the
% listing's time t = k s, E6, and its printed eq. (3), E2: the speed, not the physics).
n = 20;
Me = 7.943e15;
mu = 3.98601e14;
i = (80 + (0.5 * n)) * (pi / 180);
we = 7.29e-5;
epsilon = 11.7 * (pi / 180);
r0 = (6378.14 + 500 + (2 * n)) * 1000;
w0 = sqrt(mu / r0^3);
N = 54000;
clear Hx Hy Hz Hx0 Hy0 Hz0;
c0 = cputime();
tic;
for k = 1:N
  hx = (Me / r0^3) * ((cos(w0 * k) * ((cos(epsilon) * sin(i)) - (sin(epsilon) * cos(i) * cos(we * k)))) - (sin(w0 * k) * sin(epsilon) * sin(we * k)));
  hy = (-(Me / r0^3)) * ((cos(epsilon) * cos(i)) + (sin(epsilon) * sin(i) * cos(we * k)));
  hz = ((2 * Me) / r0^3) * ((sin(w0 * k) * ((cos(epsilon) * sin(i)) - (sin(epsilon) * cos(i) * cos(we * k)))) - (2 * sin(w0 * k) * sin(epsilon) * sin(we * k)));
  hx0 = hx / (sqrt(hx^2 + hy^2 + hz^2));
  hy0 = hy / (sqrt(hx^2 + hy^2 + hz^2));
  hz0 = hz / (sqrt(hx^2 + hy^2 + hz^2));
  Hx(:, k) = hx;
  Hy(:, k) = hy;
  Hz(:, k) = hz;
  Hx0(:, k) = hx0;
  Hy0(:, k) = hy0;
  Hz0(:, k) = hz0;
end
loop_s = toc;
loop_cpu = cputime() - c0;

t = (1:N)';  % the loop's times
[mex_cpu, mex_s] = mex_best_of(repeats, @() dipole_orbit_field(t));
printf('report loop, %d steps:          CPU %8.3f s (%.0f ns a step), wall %8.3f s\n', N, ...
       loop_cpu, loop_cpu / N * 1e9, loop_s);
printf('dipole_orbit_field, same times: CPU %8.4f s (%.0f ns a step, %.0fx faster), wall %8.4f s\n', ...
       mex_cpu, mex_cpu / N * 1e9, loop_cpu / mex_cpu, mex_s);

% dipole_field on 1e6 points: random geodetic points, IGRF-14 at one year, and each at its own.
rand('seed', 1);
P = 1e6;
lat = -90 + 180 * rand(P, 1);
lon = -180 + 360 * rand(P, 1);
alt = 2000 * rand(P, 1);
years = 2000 + 30 * rand(P, 1);
for model = {'igrf', 'wmm'}
  [cpu, wall] = mex_best_of(repeats, @() dipole_field(model{1}, 2026.5, lat, lon, alt));
  printf('dipole_field %s, 1e6 points, one year:  CPU %6.3f s (%.0f ns a point), wall %6.3f s\n', ...
         model{1}, cpu, cpu / P * 1e9, wall);
end
[cpu, wall] = mex_best_of(repeats, @() dipole_field('igrf', years, lat, lon, alt));
printf('dipole_field igrf, 1e6 points, own years: CPU %6.3f s (%.0f ns a point), wall %6.3f s\n', ...
       cpu, cpu / P * 1e9, wall);

