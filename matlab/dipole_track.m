%DIPOLE_TRACK  The field along a satellite's track (SGP4 or an ephemeris), as dipole-track.
%   T = DIPOLE_TRACK('tle', line1, line2, opts) propagates a TLE with SGP4 on dipole-track's
%   grid: from opts.start (the epoch by default) to opts.stop (a day later) every opts.step
%   seconds (10), each time from the element set's epoch.
%   T = DIPOLE_TRACK('gp', path, opts) does the same for a GP file (OMM KVN or XML, CelesTrak
%   or Space-Track JSON, CelesTrak CSV, TLEs): its only set, or the one opts.norad,
%   opts.name (OBJECT_NAME) or opts.object_id (OBJECT_ID) names.
%   T = DIPOLE_TRACK('ephemeris', utc, r_km, v_km_s, opts) takes the states at their own
%   times: utc a cell array of UTC text ('2026-06-01T00:00:00.5Z', exact), datenums (UTC,
%   rounded to the millisecond) or, in MATLAB, datetimes; r_km and v_km_s N x 3, in the
%   frame opts.frame_in ('gcrf' (default), 'eme2000', 'teme', 'itrf').
%
%   opts (a struct, optional), dipole-track's flags in their units:
%     start, stop   UTC text 'YYYY-MM-DDThh:mm:ss[.fraction]Z' or a datenum ('tle', 'gp')
%     step          seconds ('tle', 'gp')
%     model         'igrf' (default), 'wmm', 'dipole';   max_degree   N
%     frame         'itrf' (default), 'gcrf', 'teme', 'ned', 'orbit'
%     rate          true: the field's time derivative seen in that frame [T/s]
%     dut1          UT1 - UTC [s];   xp_arcsec, yp_arcsec   polar motion [arcsec]
%     table         false: a struct even where MATLAB's struct2table exists
%
%   T has dipole-track's CSV columns, each N x 1: utc (a cell array of the CSV's text, with
%   microseconds), t_s, x_itrf_km, y_itrf_km, z_itrf_km, lat_deg, lon_deg, alt_km, the field
%   [T] (Bx_ITRF_T, By_ITRF_T, Bz_ITRF_T; _GCRF_, _TEME_, _O_ likewise; BN_T, BE_T, BD_T for
%   ned), B_T, and with rate dBx_ITRF_dt_T_s, ... In Octave a struct of columns; in MATLAB a
%   table (struct2table). The values are dipole-track's with the same input, bit for bit.
%
%   Errors (identifiers): dipole:badArgument (an argument or option, named: 'opts.frame:
%   ...'), dipole:badInput (the TLE's or the file's content: line and column),
%   dipole:sgp4 (SGP4 fails at a time of the grid, e.g. decay), dipole:outOfModel (a time
%   outside the model's years).
%
%   Example:
%     l1 = '1 25544U 98067A   08264.51782528 -.00002182  00000-0 -11606-4 0  2927';
%     l2 = '2 25544  51.6416 247.4627 0006703 130.5360 325.0288 15.72125391563537';
%     T = dipole_track('tle', l1, l2, struct('step', 60, 'frame', 'ned'));
%     plot(T.t_s / 3600, [T.BN_T T.BE_T T.BD_T] * 1e9); xlabel('h'); ylabel('nT');
%
%   See also DIPOLE_FIELD, DIPOLE_ORBIT_FIELD.
