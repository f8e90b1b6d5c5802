//! Raw goniophotometer logs (CSV). (Being written: see issue 3.)
