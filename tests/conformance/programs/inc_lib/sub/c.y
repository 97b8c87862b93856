// Included by inc_lib/a.y and by includes.y; "../b.y" is relative to this file's directory.
@include "../b.y";
note("c");
