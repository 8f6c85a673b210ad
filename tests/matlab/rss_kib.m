function kib = rss_kib()
%RSS_KIB  This process's resident set size [KiB], VmRSS of /proc/self/status (Linux).
status = fileread('/proc/self/status');
kib = str2double(regexp(status, 'VmRSS:\s*(\d+)', 'tokens', 'once'));
end
