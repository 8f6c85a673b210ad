function [cpu, wall] = mex_best_of(repeats, call)
%MEX_BEST_OF  The least CPU time (cputime) and wall time (tic/toc) of `repeats` calls of
%   call (bench/octave_mex.m).
cpu = Inf;
wall = Inf;
for r = 1:repeats
  c0 = cputime();
  tic;
  call();
  wall = min(wall, toc);
  cpu = min(cpu, cputime() - c0);
end
end
