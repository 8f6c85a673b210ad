function assert_same_bits(got, want, what)
%ASSERT_SAME_BITS  got and want hold the same doubles, bit for bit (the sign of a zero and
%   NaN payloads included), in the same shape.
if ~isequal(size(got), size(want))
  error('dipole:test', '%s: size %s, expected %s', what, mat2str(size(got)), mat2str(size(want)));
end
a = typecast(double(got(:)), 'uint64');
b = typecast(double(want(:)), 'uint64');
bad = find(a ~= b, 1);
if ~isempty(bad)
  error('dipole:test', '%s: element %d is %.17g, expected %.17g (%d of %d differ)', what, ...
        bad, got(bad), want(bad), nnz(a ~= b), numel(a));
end
end
