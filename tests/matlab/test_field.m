function test_field()
%TEST_FIELD  dipole_field against dipole-field: B * 1e9 is the app's nT, bit for bit (the
%   app multiplies the same doubles by 1e9), and B is within 1 ulp of the app's nT * 1e-9
%   (1e-9 is inexact and the product rounds once more: the two roundings of a value's trip to
%   nT and back stay within one ulp of it); shapes; datenums as decimal years.
env = dipole_test_env();
rand('seed', 31);
n = 400;
lat = -90 + 180 * rand(n, 1);
lat([1 2]) = [90; -90];  % the poles
lon = -360 + 720 * rand(n, 1);
alt = -20 + 2000 * rand(n, 1);
radius = 6371.2 + alt;
year_igrf = 1900 + 135 * rand(n, 1);
year_wmm = 2025 + 5 * rand(n, 1);
% the model, its years, the options, dipole-field's flags
cases = {
  'igrf', year_igrf, {}, '--geodetic --model igrf'
  'wmm', year_wmm, {}, '--geodetic --model wmm'
  'dipole', year_igrf, {}, '--geodetic --model dipole'
  'igrf', year_igrf, {'max_degree', 5}, '--geodetic --model igrf --max-degree 5'
  'igrf', year_igrf, {'geocentric'}, '--model igrf'
  'wmm', year_wmm, {'geocentric', 'max_degree', 9}, '--model wmm --max-degree 9'
};
for c = 1:size(cases, 1)
  [model, year, extra, flags] = cases{c, :};
  geocentric = any(strcmp(extra, 'geocentric'));
  second = alt;
  if geocentric
    second = radius;
  end
  nT = app_field_nT(env, flags, year, second, 90 - lat, lon);
  B = dipole_field(model, year, lat, lon, second, extra{:});
  assert_same_bits(B * 1e9, nT, [flags ': B * 1e9 against the app''s nT']);
  err = abs(B - nT * 1e-9);
  if any(err(:) > eps(B(:)))  % 1 ulp: see the header
    error('dipole:test', '%s: |B - nT * 1e-9| up to %g ulp', flags, max(err(:) ./ eps(B(:))));
  end
end
% Shapes: three outputs of the points' shape, scalars applying to every point.
lat3 = reshape(lat(1:24), 2, 3, 4);
lon3 = reshape(lon(1:24), 2, 3, 4);
[BN, BE, BD] = dipole_field('igrf', 2026.25, lat3, lon3, 500);
if ~isequal(size(BN), [2 3 4]) || ~isequal(size(BE), [2 3 4]) || ~isequal(size(BD), [2 3 4])
  error('dipole:test', 'the three outputs are %s, not 2x3x4', mat2str(size(BN)));
end
B = dipole_field('igrf', 2026.25 * ones(24, 1), lat(1:24), lon(1:24), 500 * ones(24, 1));
assert_same_bits([BN(:) BE(:) BD(:)], B, 'the 2x3x4 points against the same points as columns');
B_row = dipole_field('igrf', 2026.25, lat(1:24)', lon(1:24)', 500);
assert_same_bits(B_row, B, 'a row of points: N x 3');
[BN1, BE1, BD1] = dipole_field('igrf', 2026.25, lat(1:24)', lon(1:24)', 500);
if ~isequal(size(BN1), [1 24])
  error('dipole:test', 'a 1x24 row gives %s', mat2str(size(BN1)));
end
% Times as datenums: the decimal year of the UTC instant, hand-derived. 2025-07-02T12:00Z is
% 182.5 days into a 365-day year: 2025.5; 2024-07-02T00:00Z is 183 days into a 366-day one:
% 2024.5 (both exact in binary).
years = [2025.5; 2024.5];
dn = [datenum(2025, 7, 2, 12, 0, 0); datenum(2024, 7, 2)];
assert_same_bits(dipole_field('igrf', dn, [10; 10], [20; 20], [400; 400]), ...
                 dipole_field('igrf', years, [10; 10], [20; 20], [400; 400]), 'datenums');
% After 2030 (IGRF-14's warning year, as dipole-field's): the warning dipole:extrapolated.
lastwarn('', '');
dipole_field('igrf', 2030, 0, 0, 0);
[~, id] = lastwarn();
if ~isempty(id)
  error('dipole:test', '2030: a warning %s', id);
end
dipole_field('igrf', [2029 2030.5], 0, 0, 0);
[~, id] = lastwarn();
if ~strcmp(id, 'dipole:extrapolated')
  error('dipole:test', '2030.5: no dipole:extrapolated warning (%s)', id);
end
rmdir_quiet(env.tmp);
disp('test_field: passed');
end

function rmdir_quiet(d)
confirm_recursive_rmdir(false, 'local');
rmdir(d, 's');
end
