function test_errors()
%TEST_ERRORS  Every refusal raises its identifier, and its message names the argument.
l1 = '1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927';
l2 = '2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537';
utc = {'2026-06-01T00:00:00Z'; '2026-06-01T00:01:00Z'};
r = [7000 0 0; 0 7000 0];
v = [0 7.5 0; -7.5 0 0];
env = dipole_test_env();
decay = fullfile(env.source, 'tests', 'data', 'tle_track_decay.tle');
d = strsplit(fileread(decay), "\n");
d = d(~cellfun(@isempty, regexp(d, '^[12] ')));
bad = 'dipole:badArgument';
% the call, its identifier, a part of its message
cases = {
  @() dipole_orbit_field('x'), bad, 't: must be a real double array'
  @() dipole_orbit_field(1, 2, 3), bad, '1 or 2 arguments'
  @() dipole_orbit_field(0, 5), bad, 'opts: must be a 1x1 struct'
  @() dipole_orbit_field(0, struct('foo', 1)), bad, 'opts.foo: not an option'
  @() dipole_orbit_field(0, struct('n', 201)), bad, 'opts.n: ''201'' is out of range'
  @() dipole_orbit_field(0, struct('n', 2.5)), bad, 'opts.n: ''2.5'' is not an integer'
  @() dipole_orbit_field(0, struct('r0_km', 6000)), bad, 'opts.r0_km: '
  @() dipole_orbit_field(0, struct('r0_km', 7000, 'altitude_km', 500)), bad, ...
      'opts.r0_km and opts.altitude_km both set the orbit radius'
  @() dipole_orbit_field(0, struct('inclination_deg', NaN)), bad, 'opts.inclination_deg: ''nan'' is not a finite number'
  @() dipole_orbit_field(0, struct('frame', 'body')), bad, 'opts.frame: ''body'' is not a known choice'
  @() dipole_orbit_field(0, struct('frame', 3)), bad, 'opts.frame: must be a character vector'
  @() dipole_orbit_field(0, struct('rate', 2)), bad, 'opts.rate: must be true or false'
  @() dipole_orbit_field(0, struct('model', 'wmm', 'epoch', 2031)), bad, 'opts.epoch'
  @() dipole_orbit_field(0, struct('max_degree', 3)), bad, 'opts.max_degree applies to igrf and wmm'
  @() dipole_orbit_field(0, struct('dt', 1)), bad, 't and opts.dt'
  @() dipole_orbit_field([], struct('dt', 0)), bad, 'opts.dt: ''0'' is out of range'
  @() dipole_orbit_field([0 2e9]), bad, 't(2) = 2e+09 s is out of range'
  @() dipole_field('igrf', 2025, 0, 0), bad, '4 arguments'
  @() dipole_field('egm', 2025, 0, 0, 0), bad, 'model: ''egm'' is not a known choice'
  @() dipole_field('igrf', 2025, [1 2], [1 2 3], 0), bad, 'shapes differ (lon_deg)'
  @() dipole_field('igrf', 2025, [1 95], 0, 0), bad, 'lat_deg(2) = 95 is out of range; allowed: [-90, 90]'
  @() dipole_field('igrf', 2025, 0, 400, 0), bad, 'lon_deg(1) = 400 is out of range'
  @() dipole_field('igrf', 2025, 0, 0, -3000), bad, 'alt_km(1) = -3000 is out of range'
  @() dipole_field('igrf', 2025, 0, 0, 100, 'geocentric'), bad, 'radius_km(1) = 100 is out of range'
  @() dipole_field('igrf', [2025 1800], 0, 0, 0), bad, 'time(2) = 1800 (decimal year) is out of range'
  @() dipole_field('wmm', 2024, 0, 0, 0), bad, 'time(1) = 2024 (decimal year) is out of range; allowed: [2025, 2030]'
  @() dipole_field('igrf', NaN, 0, 0, 0), bad, 'time(1) = nan'
  @() dipole_field('igrf', datenum(1960, 1, 1), 0, 0, 0), bad, 'time(1) is before 1972-01-01'
  @() dipole_field('igrf', 'x', 0, 0, 0), bad, 'time: must be a real double array'
  @() dipole_field('igrf', 2025, int8(0), 0, 0), bad, 'lat_deg: must be a real double array'
  @() dipole_field('igrf', 2025, 0, 0, 0, 'max_degree', 14), bad, '''max_degree'' 14: max_degree must be in'
  @() dipole_field('dipole', 2025, 0, 0, 0, 'max_degree', 2), bad, '''max_degree'' applies to igrf and wmm'
  @() dipole_field('igrf', 2025, 0, 0, 0, 'sideways'), bad, 'option 6: ''sideways'' is not an option'
  @() dipole_track(), bad, 'no source'
  @() dipole_track('sp3', 'x'), bad, 'source: ''sp3'' is not a known choice'
  @() dipole_track('tle', l1), bad, '2 arguments'
  @() dipole_track('tle', l1, l2(1:60)), 'dipole:badInput', 'line2'
  @() dipole_track('tle', l1, l2, struct('frame', 'body')), bad, 'opts.frame: ''body'' needs an attitude'
  @() dipole_track('tle', l1, l2, struct('frame', 'ecef')), bad, 'opts.frame: ''ecef'' is not a known choice'
  @() dipole_track('tle', l1, l2, struct('step', -1)), bad, 'opts.step: ''-1'' is out of range'
  @() dipole_track('tle', l1, l2, struct('dut1', 1)), bad, 'opts.dut1: ''1'' is out of range'
  @() dipole_track('tle', l1, l2, struct('start', '2008-09-20 13:00')), bad, 'opts.start: '
  @() dipole_track('tle', l1, l2, struct('start', '2008-09-21T00:00:00Z', 'stop', '2008-09-20T00:00:00Z')), bad, 'opts.stop is before opts.start'
  @() dipole_track('tle', l1, l2, struct('model', 'dipole', 'max_degree', 3)), bad, 'opts.max_degree applies to igrf and wmm'
  @() dipole_track('tle', l1, l2, struct('model', 'wmm')), 'dipole:outOfModel', 'outside the wmm model''s validity'
  @() dipole_track('tle', l1, l2, struct('frame_in', 'teme')), bad, 'opts.frame_in: not an option of the ''tle'' source'
  @() dipole_track('tle', l1, l2, struct('table', 'yes')), bad, 'opts.table: must be true or false'
  @() dipole_track('tle', d{1}, d{2}, struct('step', 3600, 'stop', '2031-01-01T00:00:00Z')), 'dipole:sgp4', 'SGP4 fails at'
  @() dipole_track('gp', '/nonexistent/gp.kvn'), 'dipole:badInput', '/nonexistent/gp.kvn'
  @() dipole_track('gp', fullfile(env.source, 'tests', 'data', 'gp_omm.kvn'), struct('norad', 1)), 'dipole:badInput', 'catalogue number'
  @() dipole_track('gp', fullfile(env.source, 'tests', 'data', 'gp_omm.kvn'), struct('norad', -1)), bad, 'opts.norad'
  @() dipole_track('ephemeris', utc, r(1, :), v), bad, 'r_km: must be a real 2 x 3 matrix'
  @() dipole_track('ephemeris', utc, r, [v(1, :); NaN 0 0]), bad, 'v_km_s(2, 1) = nan is not finite'
  @() dipole_track('ephemeris', {'2026-06-01'; 'x'}, r, v), bad, 'utc{1}: '
  @() dipole_track('ephemeris', [1 2], r, v), bad, 'utc(1) = 1 is not a datenum'
  @() dipole_track('ephemeris', utc, r, v, struct('step', 10)), bad, 'opts.step: not an option of the ''ephemeris'' source'
  @() dipole_track('ephemeris', utc, r, v, struct('frame_in', 'j2000')), bad, 'opts.frame_in: ''j2000'' is not a known choice'
};
for k = 1:size(cases, 1)
  [call, id, part] = cases{k, :};
  try
    call();
  catch e
    if ~strcmp(e.identifier, id) || isempty(strfind(e.message, part))
      error('dipole:test', 'case %d (%s): %s "%s"; expected %s with "%s"', k, ...
            func2str(call), e.identifier, e.message, id, part);
    end
    continue;
  end
  error('dipole:test', 'case %d (%s): no error; expected %s', k, func2str(call), id);
end
confirm_recursive_rmdir(false, 'local');
rmdir(env.tmp, 's');
printf('test_errors: passed (%d refusals)\n', size(cases, 1));
end
