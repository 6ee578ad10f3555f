//! `load` and the payload flags: bad payloads refused with one line naming them.

use crate::common::cli;

#[test]
fn bad_payloads_exit_2_with_one_line_naming_them() {
    for (args, needle) in [
        (&["load", "--payload", "-10:400:17"][..], "payload"),
        (
            &["load", "--payload", "0:400:17", "--payload-position", "2.5"][..],
            "payload-position",
        ),
        (&["load", "--payload", "400:0:17"][..], "payload"),
        (&["load", "--payload", "0:400:0"][..], "payload"),
        (&["load", "--payload", "0:400"][..], "payload"),
        (&["response", "--payload", "-1"][..], "payload"),
        (
            &["modes", "--payload-position", "-3"][..],
            "payload-position",
        ),
    ] {
        let (code, _, stderr) = cli(args);
        assert_eq!(code, 2, "{args:?}: {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{args:?}: {stderr}");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
        assert!(stderr.contains("valid"), "{args:?}: {stderr}");
    }
}
