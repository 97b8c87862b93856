// Every comparison rule of spec section 6. Value order: decimal integers (optional
// leading "-", digits only) first, by numeric value, equal values by their text; all other
// strings by bytes. Set comparisons: == != <= (subset) < (proper) >= > (superset). Each
// case records <name, "true"/"false">; the expectation lists the values the spec demands.
fluent res[String][{"true", "false"}];
fluent f[{"a", "b", "c"}];
fluent g[String][String];
f = {"a", "b"};
g = {<"a", "bc">};
$x = "a";
if "9" < "10" then res += {<"v01 9<10", "true">}; else res += {<"v01 9<10", "false">}; end if
if "10" < "9" then res += {<"v02 10<9", "true">}; else res += {<"v02 10<9", "false">}; end if
if "10" > "9" then res += {<"v03 10>9", "true">}; else res += {<"v03 10>9", "false">}; end if
if "10" >= "9" then res += {<"v04 10>=9", "true">}; else res += {<"v04 10>=9", "false">}; end if
if "-3" < "2" then res += {<"v05 -3<2", "true">}; else res += {<"v05 -3<2", "false">}; end if
if "-10" < "-9" then res += {<"v06 -10<-9", "true">}; else res += {<"v06 -10<-9", "false">}; end if
if "-3" < "-2" then res += {<"v07 -3<-2", "true">}; else res += {<"v07 -3<-2", "false">}; end if
if "10" < "a" then res += {<"v08 10<a", "true">}; else res += {<"v08 10<a", "false">}; end if
if "a" > "10" then res += {<"v09 a>10", "true">}; else res += {<"v09 a>10", "false">}; end if
if "2" < "1a" then res += {<"v10 2<1a", "true">}; else res += {<"v10 2<1a", "false">}; end if
if "1a" < "2" then res += {<"v11 1a<2", "true">}; else res += {<"v11 1a<2", "false">}; end if
if "a10" < "a9" then res += {<"v12 a10<a9", "true">}; else res += {<"v12 a10<a9", "false">}; end if
if "007" < "7" then res += {<"v13 007<7", "true">}; else res += {<"v13 007<7", "false">}; end if
if "7" < "007" then res += {<"v14 7<007", "true">}; else res += {<"v14 7<007", "false">}; end if
if "007" <= "7" then res += {<"v15 007<=7", "true">}; else res += {<"v15 007<=7", "false">}; end if
if "007" >= "7" then res += {<"v16 007>=7", "true">}; else res += {<"v16 007>=7", "false">}; end if
if "007" == "7" then res += {<"v17 007==7", "true">}; else res += {<"v17 007==7", "false">}; end if
if "007" != "7" then res += {<"v18 007!=7", "true">}; else res += {<"v18 007!=7", "false">}; end if
if "9" < "010" then res += {<"v19 9<010", "true">}; else res += {<"v19 9<010", "false">}; end if
if "-0" < "0" then res += {<"v20 -0<0", "true">}; else res += {<"v20 -0<0", "false">}; end if
if "-0" == "0" then res += {<"v21 -0==0", "true">}; else res += {<"v21 -0==0", "false">}; end if
if "7" <= "7" then res += {<"v22 7<=7", "true">}; else res += {<"v22 7<=7", "false">}; end if
if "7" >= "7" then res += {<"v23 7>=7", "true">}; else res += {<"v23 7>=7", "false">}; end if
if "7" < "7" then res += {<"v24 7<7", "true">}; else res += {<"v24 7<7", "false">}; end if
if "7" > "7" then res += {<"v25 7>7", "true">}; else res += {<"v25 7>7", "false">}; end if
if "B" < "a" then res += {<"v26 B<a", "true">}; else res += {<"v26 B<a", "false">}; end if
if "a" < "ab" then res += {<"v27 a<ab", "true">}; else res += {<"v27 a<ab", "false">}; end if
if "10" < "+5" then res += {<"v28 10<+5", "true">}; else res += {<"v28 10<+5", "false">}; end if
if "99999999999999999999999" < "100000000000000000000000" then res += {<"v29 big<bigger", "true">}; else res += {<"v29 big<bigger", "false">}; end if
if "-99999999999999999999999" > "-100000000000000000000000" then res += {<"v30 -big>-bigger", "true">}; else res += {<"v30 -big>-bigger", "false">}; end if
if "abc" == "abc" then res += {<"v31 eq", "true">}; else res += {<"v31 eq", "false">}; end if
if "abc" != "abd" then res += {<"v32 neq", "true">}; else res += {<"v32 neq", "false">}; end if
if "a" == "a " then res += {<"v33 trailing-blank", "true">}; else res += {<"v33 trailing-blank", "false">}; end if
if $x + "b" == "ab" then res += {<"v34 var-concat", "true">}; else res += {<"v34 var-concat", "false">}; end if
if "9" < "a10" then res += {<"v35 9<a10", "true">}; else res += {<"v35 9<a10", "false">}; end if
if "z" < "-1" then res += {<"v36 z<-1?", "true">}; else res += {<"v36 z<-1?", "false">}; end if
if f == {"b", "a"} then res += {<"s01 == reordered", "true">}; else res += {<"s01 == reordered", "false">}; end if
if f == {"a"} then res += {<"s02 == other", "true">}; else res += {<"s02 == other", "false">}; end if
if f != {"a"} then res += {<"s03 != other", "true">}; else res += {<"s03 != other", "false">}; end if
if f != {"a", "b"} then res += {<"s04 != same", "true">}; else res += {<"s04 != same", "false">}; end if
if {"a"} <= f then res += {<"s05 <= subset", "true">}; else res += {<"s05 <= subset", "false">}; end if
if f <= f then res += {<"s06 <= self", "true">}; else res += {<"s06 <= self", "false">}; end if
if {"c"} <= f then res += {<"s07 <= not", "true">}; else res += {<"s07 <= not", "false">}; end if
if {"a"} < f then res += {<"s08 < proper", "true">}; else res += {<"s08 < proper", "false">}; end if
if f < f then res += {<"s09 < self", "true">}; else res += {<"s09 < self", "false">}; end if
if f >= {"a"} then res += {<"s10 >= superset", "true">}; else res += {<"s10 >= superset", "false">}; end if
if f >= f then res += {<"s11 >= self", "true">}; else res += {<"s11 >= self", "false">}; end if
if f >= {"c"} then res += {<"s12 >= not", "true">}; else res += {<"s12 >= not", "false">}; end if
if f > {"a"} then res += {<"s13 > proper", "true">}; else res += {<"s13 > proper", "false">}; end if
if f > f then res += {<"s14 > self", "true">}; else res += {<"s14 > self", "false">}; end if
if {} < f then res += {<"s15 empty<f", "true">}; else res += {<"s15 empty<f", "false">}; end if
if {} <= {} then res += {<"s16 empty<=empty", "true">}; else res += {<"s16 empty<=empty", "false">}; end if
if {} < {} then res += {<"s17 empty<empty", "true">}; else res += {<"s17 empty<empty", "false">}; end if
if {<"ab", "c">} == {<"a", "bc">} then res += {<"s18 tuples elementwise", "true">}; else res += {<"s18 tuples elementwise", "false">}; end if
if g == {<"a", "bc">} then res += {<"s19 tuples equal", "true">}; else res += {<"s19 tuples equal", "false">}; end if
if {"7"} == {"007"} then res += {<"s20 007 in sets", "true">}; else res += {<"s20 007 in sets", "false">}; end if
if f - {"a"} == {"b"} then res += {<"s21 set expr", "true">}; else res += {<"s21 set expr", "false">}; end if
if f + {"c"} > f then res += {<"s22 union superset", "true">}; else res += {<"s22 union superset", "false">}; end if
if f <= {"a", "c"} then res += {<"s23 incomparable", "true">}; else res += {<"s23 incomparable", "false">}; end if
if f >= {"a", "c"} then res += {<"s24 incomparable rev", "true">}; else res += {<"s24 incomparable rev", "false">}; end if
