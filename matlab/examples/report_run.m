% REPORT_RUN  The report's MATLAB listing (Ors, ITU UCK421E: the tilted-dipole field along
% the satellite's orbit, 54000 samples of 0.1 s), rewritten on dipole_orbit_field and
% corrected as docs/differences-from-report.md says:
%   E1, E2  eqs. (2) and (3) as the physics has them (the report's listing followed printed
%           eq. (3); its Hz figure carries E2, E8): dipole_orbit_field computes the corrected
%           closed form;
%   E4      the tilt 11.7 is in degrees, and eq. (4) is a unit vector (the "direction cosines");
%   E5      N = 54000 samples (the listing's N = 54000 * dt made 5400);
%   E6      the field at t = k dt (the listing evaluated cos(w0 * k), i.e. t = k seconds);
%   E7      each figure's time axis is the times the samples have (0 .. 5399.9 s; the
%           listing's t = 0:dt:(N-1)*dt was off by a factor of 10).
% The six figures go to out_dir (set it before running the script; 'report_figures' by
% default) as PNG files, with the figures kept off-screen: it runs headless in Octave
% (octave-cli, gnuplot) and in MATLAB (matlab -batch).
%
%   addpath <build>/matlab            % the MEX files (or run build_dipole.m in matlab/)
%   out_dir = tempname(); report_run  % hx.png ... hz0.png in out_dir

n = 20;        % the report's student sequence number
dt = 0.1;      % the sample time [s]
N = 54000;     % samples (E5)
t = (0:N - 1)' * dt;  % the times the samples have (E6, E7)

% The report's case n (eq. (1)-(3) with Me = 7.943e15 Wb m, mu = 3.98601e14 m^3/s^2,
% i = 80 + 0.5 n deg, r0 = 6378.14 + 500 + 2 n km, we = 7.29e-5 rad/s, eps = 11.7 deg): every
% parameter spelled out as the listing has it; dipole_orbit_field(t) alone is the same run.
opts = struct('n', n, 'moment', 7.943e15, 'mu', 3.98601e14, ...
              'inclination_deg', 80 + 0.5 * n, 'r0_km', 6378.14 + 500 + 2 * n, ...
              'earth_rate', 7.29e-5, 'tilt_deg', 11.7);
[H, H0] = dipole_orbit_field(t, opts);  % H [T] (eqs. 1-3), H0 = H / |H| (eq. 4), N x 3

if ~exist('out_dir', 'var')
  out_dir = 'report_figures';
end
if ~exist(out_dir, 'dir')
  mkdir(out_dir);
end
% Octave without a display draws with gnuplot, whose own PNG terminal needs no Ghostscript.
device = '-dpng';
if exist('OCTAVE_VERSION', 'builtin') && strcmp(graphics_toolkit(), 'gnuplot')
  device = '-dpngcairo';
  warning('off', 'Octave:gnuplot-graphics');
end
names = {'hx', 'hy', 'hz', 'hx0', 'hy0', 'hz0'};
titles = {'x-component of the Magnetic Field Vector of Earth', ...
          'y-component of the Magnetic Field Vector of Earth', ...
          'z-component of the Magnetic Field Vector of Earth', ...
          'x-component of the unit vector of the field (direction cosine)', ...
          'y-component of the unit vector of the field (direction cosine)', ...
          'z-component of the unit vector of the field (direction cosine)'};
labels = {'H_{x} (T)', 'H_{y} (T)', 'H_{z} (T)', 'H_{x_{0}}', 'H_{y_{0}}', 'H_{z_{0}}'};
values = [H H0];
for k = 1:6
  f = figure('visible', 'off');
  plot(t, values(:, k));
  grid on;
  title(['Variation of the ' titles{k} ' with respect to time']);
  xlabel('Time (s)');
  ylabel(labels{k});
  print(f, fullfile(out_dir, [names{k} '.png']), device);
  close(f);
end
fprintf('report_run: |H| from %.4g to %.4g T; six figures in %s\n', ...
        min(sqrt(sum(H .^ 2, 2))), max(sqrt(sum(H .^ 2, 2))), out_dir);
