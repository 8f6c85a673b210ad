function cols = read_npy_records(path)
%READ_NPY_RECORDS  The columns of a .npy 1.0 record array as the apps write it (little-endian
%   '<f8' fields, and '<M8[us]' for dipole-track's utc: kept as int64 microseconds), as a
%   struct of N x 1 columns. Reads the bytes as written: no text, no rounding.
f = fopen(path, 'r');
magic = fread(f, 6, 'uint8=>char')';
if ~strcmp(magic, [char(147) 'NUMPY'])
  fclose(f);
  error('dipole:test', '%s: not a .npy file', path);
end
fread(f, 2, 'uint8');  % version 1.0
len = fread(f, 1, 'uint16', 0, 'ieee-le');
header = fread(f, len, 'uint8=>char')';
body = fread(f, Inf, 'uint8=>uint8');
fclose(f);
names = regexp(header, '\(''([^'']+)'', ''([^'']+)''\)', 'tokens');
n_fields = numel(names);
rows = numel(body) / (8 * n_fields);
if rows ~= round(rows)
  error('dipole:test', '%s: %d bytes of records for %d fields', path, numel(body), n_fields);
end
words = reshape(body, 8, n_fields, rows);
cols = struct();
for k = 1:n_fields
  bytes = reshape(words(:, k, :), [], 1);
  if strcmp(names{k}{2}, '<f8')
    cols.(names{k}{1}) = typecast(bytes, 'double');
  else
    cols.(names{k}{1}) = typecast(bytes, 'int64');
  end
end
end
