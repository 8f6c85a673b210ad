function test_memory()
%TEST_MEMORY  Memory does not grow over 1e4 calls of each function, for results and for
%   refusals: the resident set (VmRSS) after 1e4 calls within 1 MiB of the one before, after
%   1e4 warm-up calls of each. The warm-up fills the models' caches and the allocators' pools:
%   measured, a refusal's RSS grows by 2.7 MiB over its first 2e4 calls, 0.9 MiB over the next
%   2e4, then by 0 (as does a plain Octave error's, by less), while a leak grows alike in every
%   block. 1 MiB over 1e4 calls: a leak of 105 bytes a call or more fails, i.e. any lost result
%   array here (the smallest, 3 x 3 doubles, is 72 bytes of data plus its header) or a lost
%   refusal message (over 100 characters each).
l1 = '1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927';
l2 = '2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537';
utc = {'2026-06-01T00:00:00Z'; '2026-06-01T00:01:00Z'};
r = [7000 0 0; 0 7000 0];
v = [0 7.5 0; -7.5 0 0];
t = (0:9)' * 10;
opts = struct('rate', true, 'frame', 'eci');
track_opts = struct('step', 600, 'stop', '2008-09-20T14:00:00Z', 'frame', 'orbit', 'rate', true);
calls = {
  @() dipole_orbit_field(t, opts)
  @() dipole_field('igrf', 2025.5, [10 20 30], [1 2 3], 400)
  @() dipole_track('tle', l1, l2, track_opts)
  @() dipole_track('ephemeris', utc, r, v)
  @() refuse(@() dipole_orbit_field(t, struct('r0_km', 1)))
  @() refuse(@() dipole_field('igrf', 2025.5, 95, 0, 0))
  @() refuse(@() dipole_track('tle', l1, l2, struct('frame', 'body')))
};
for k = 1:numel(calls)
  for j = 1:10000
    calls{k}();
  end
end
% Each call on its own: its 1e4 repetitions against the allowance.
allowance_kib = 1024;  % see the header
for k = 1:numel(calls)
  call = calls{k};
  before = rss_kib();
  for j = 1:10000
    call();
  end
  grown = rss_kib() - before;
  printf('test_memory: %s: RSS %+d KiB over 1e4 calls (from %d KiB)\n', func2str(call), ...
         grown, before);
  if grown > allowance_kib
    error('dipole:test', '%s: RSS grew by %d KiB over 1e4 calls; allowed: %d KiB', ...
          func2str(call), grown, allowance_kib);
  end
end
disp('test_memory: passed');
end

function refuse(call)
try
  call();
catch
  return;
end
error('dipole:test', 'no refusal');
end
