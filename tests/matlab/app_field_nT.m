function nT = app_field_nT(env, flags, year, second_km, colat_deg, lon_deg)
%APP_FIELD_NT  dipole-field's X, Y, Z [nT] (N x 3) at the points given as its input columns,
%   each written as %.17g (which reads back to the same double) and its output read back
%   with str2double (correctly rounded: the shortest text gives the app's double).
in = fullfile(env.tmp, 'points.txt');
out = fullfile(env.tmp, 'field.csv');
f = fopen(in, 'w');
fprintf(f, '%.17g %.17g %.17g %.17g\n', [year(:) second_km(:) colat_deg(:) lon_deg(:)]');
fclose(f);
run_app(sprintf('"%s" %s -o "%s" < "%s" 2>/dev/null', env.field, flags, out, in));
lines = strsplit(strtrim(fileread(out)), "\n");
lines = lines(2:end);
nT = zeros(numel(lines), 3);
for k = 1:numel(lines)
  parts = strsplit(lines{k}, ',');
  nT(k, :) = str2double(parts(1:3));
end
end
