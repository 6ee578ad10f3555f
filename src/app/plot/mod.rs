//! What every plot shares: axes with titles, units and readable ticks, colours and number
//! formats, the record of what was drawn (which the tests read), and the road's marks on the
//! frequency axes.

pub(crate) mod axis;
pub(crate) mod drawn;
pub(crate) mod helpers;
pub(crate) mod road_marks;
