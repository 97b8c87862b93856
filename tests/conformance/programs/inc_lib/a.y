// Included by includes.y.
@include "b.y";
@include "sub/c.y";
note("a");
