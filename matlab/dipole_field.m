%DIPOLE_FIELD  The geomagnetic field (IGRF-14, WMM2025 or the epoch dipole) at points, as dipole-field.
%   B = DIPOLE_FIELD(model, time, lat_deg, lon_deg, alt_km) gives the field [T] in the local
%   geodetic north/east/down frame (WGS84) at the points, as an N x 3 matrix [B_north,
%   B_east, B_down] with the points in column order. model is 'igrf', 'wmm' or 'dipole'.
%   time, lat_deg (geodetic latitude), lon_deg (east longitude) and alt_km (height above the
%   WGS84 ellipsoid) are arrays of one shape, or scalars that apply to every point.
%   [BN, BE, BD] = DIPOLE_FIELD(...) gives the three components as arrays of the points'
%   shape.
%
%   time is a decimal year (values below 1e5, e.g. 2025.5), a datenum (from 1e5 on, UTC,
%   days of 86400 s, rounded to the millisecond: a datenum itself holds only ~10 us), or in
%   MATLAB a datetime (UTC); a datenum or datetime becomes the decimal year of its UTC
%   instant, leap years and leap seconds counted, as dipole-track does.
%
%   DIPOLE_FIELD(model, time, lat_deg, lon_deg, radius_km, 'geocentric') takes the geocentric
%   latitude and the radius from the Earth's centre [km], and gives the field in the
%   geocentric north/east/down frame. DIPOLE_FIELD(..., 'max_degree', N) truncates the model
%   at degree N (igrf 1..13, wmm 1..12).
%
%   Ranges (dipole-field's): time 1900..2035 (igrf; a warning dipole:extrapolated after
%   2030), 2025..2030 (wmm); lat_deg -90..90; lon_deg -360..360; alt_km -2500..1e5;
%   radius_km 3485..1e5.
%
%   The values are dipole-field's, in tesla: B * 1e9 is its output in nT, bit for bit, with
%   the colatitude 90 - lat_deg as its input.
%
%   Errors (identifiers): dipole:badArgument (a type, a shape, a value out of range, naming
%   the argument and the element, e.g. 'lat_deg(3) = 95 is out of range; allowed: [-90, 90]').
%
%   Example:
%     [lat, lon] = meshgrid(-89:1:89, -180:1:180);
%     [BN, BE, BD] = dipole_field('igrf', 2026.0, lat, lon, 0);
%     F = sqrt(BN.^2 + BE.^2 + BD.^2);                     % same shape as lat
%     B = dipole_field('wmm', datenum(2027, 3, 1), 45, 7, 0.5);
%
%   See also DIPOLE_ORBIT_FIELD, DIPOLE_TRACK.
