/* Every public enum round-trips name <-> value (nb_<enum>_name, nb_<enum>_from_name); names are
 * distinct; a value outside the enum has no name; an unknown name is refused naming the accepted
 * ones; the old *_str functions still give the same names. */
#include <check.h>
#include <stdio.h>
#include <string.h>

#include "neatbiped/neatbiped.h"

/* For each enum: its values 0 .. n-1 round-trip, the names are distinct, value n has no name (NULL,
 * or "?" for nb_dof_name / nb_segment_name, which lib/biped keeps), and a wrong name is refused. */
#define ROUND_TRIP(E, N, NONAME)                                                                          \
    do {                                                                                                  \
        int i_, j_;                                                                                       \
        char msg_[512];                                                                                   \
        nb_##E v_;                                                                                        \
        for (i_ = 0; i_ < (N); i_++) {                                                                    \
            const char *nm_ = nb_##E##_name((nb_##E)i_);                                                 \
            ck_assert_msg(nm_ != NULL && *nm_, #E " %d has no name", i_);                                 \
            ck_assert_msg(nb_##E##_from_name(nm_, &v_, msg_, sizeof msg_) == NB_OK, "%s", msg_);          \
            ck_assert_int_eq((int)v_, i_);                                                                \
            for (j_ = 0; j_ < i_; j_++) ck_assert_str_ne(nm_, nb_##E##_name((nb_##E)j_));                 \
        }                                                                                                 \
        if (NONAME) ck_assert_ptr_null(nb_##E##_name((nb_##E)(N)));                                       \
        else ck_assert_str_eq(nb_##E##_name((nb_##E)(N)), "?");                                           \
        ck_assert_int_eq(nb_##E##_from_name("no-such-name", &v_, msg_, sizeof msg_), NB_ERR_NOT_FOUND);   \
        ck_assert_msg(strstr(msg_, "no-such-name") && strstr(msg_, nb_##E##_name((nb_##E)0)), "%s", msg_); \
        ck_assert_int_eq(nb_##E##_from_name(NULL, &v_, msg_, sizeof msg_), NB_ERR_INVALID_ARG);         \
        counted += (N);                                                                                   \
    } while (0)

START_TEST(test_every_enum_round_trips)
{
    int counted = 0;
    ROUND_TRIP(status, NB_ERR_INTERNAL + 1, 1);
    ROUND_TRIP(sex, NB_SEX_MALE + 1, 1);
    ROUND_TRIP(segment, NB_SEG_COUNT, 0);
    ROUND_TRIP(dof, NB_DOF_COUNT, 0);
    ROUND_TRIP(ctrl, NB_CTRL_COUNT, 1);
    ROUND_TRIP(node_kind, NB_NODE_HIDDEN + 1, 1);
    ROUND_TRIP(distance_of, NB_DISTANCE_HINDMOST_FOOT + 1, 1);
    ROUND_TRIP(termination, NB_TERM_TOUCHED + 1, 1);
    ROUND_TRIP(export_precision, NB_EXPORT_FLOAT + 1, 1);
    ROUND_TRIP(motif_null, NB_MOTIF_NULL_DEGREE + 1, 1);
    ck_assert_int_eq(counted, 12 + 2 + 8 + 15 + 7 + 4 + 2 + 5 + 2 + 2);
}
END_TEST

/* The names are the ones the documents and programs already use; the old functions agree. */
START_TEST(test_names_match_the_old_ones)
{
    int i;
    ck_assert_str_eq(nb_status_name(NB_ERR_PARSE), "parse");
    ck_assert_str_eq(nb_sex_name(NB_SEX_FEMALE), "female");
    ck_assert_str_eq(nb_ctrl_name(NB_CTRL_KNEE_L), "knee_l");
    ck_assert_str_eq(nb_node_kind_name(NB_NODE_HIDDEN), "hidden");
    ck_assert_str_eq(nb_export_precision_name(NB_EXPORT_FLOAT), "float");
    ck_assert_str_eq(nb_motif_null_name(NB_MOTIF_NULL_MUTUAL), "mutual");
    for (i = 0; i <= NB_TERM_TOUCHED; i++) ck_assert_str_eq(nb_termination_name((nb_termination)i), nb_termination_str((nb_termination)i));
    ck_assert_str_eq(nb_termination_str((nb_termination)99), "unknown");   /* kept as it was */
    ck_assert_ptr_null(nb_termination_name((nb_termination)99));
    for (i = 0; i <= NB_DISTANCE_HINDMOST_FOOT; i++)
        ck_assert_str_eq(nb_distance_of_name((nb_distance_of)i), nb_distance_of_str((nb_distance_of)i));
    /* nb_status_str keeps its sentence; the name is the short form inside it */
    ck_assert_ptr_nonnull(strstr(nb_status_str(NB_ERR_PARSE), "PARSE"));
    /* case matters: "Time" is not "time" */
    {
        nb_termination t;
        ck_assert_int_eq(nb_termination_from_name("Time", &t, NULL, 0), NB_ERR_NOT_FOUND);
    }
}
END_TEST

int main(void)
{
    Suite *s = suite_create("names");
    TCase *t = tcase_create("names");
    SRunner *r;
    int failed;
    tcase_add_test(t, test_every_enum_round_trips);
    tcase_add_test(t, test_names_match_the_old_ones);
    suite_add_tcase(s, t);
    r = srunner_create(s);
    srunner_run_all(r, CK_NORMAL);
    failed = srunner_ntests_failed(r);
    srunner_free(r);
    return failed ? 1 : 0;
}
