/* Private test hooks of lib/biped (not installed). */
#ifndef NB_BIPED_TEST_H
#define NB_BIPED_TEST_H
#ifdef __cplusplus
extern "C" {
#endif
/* Routes Bullet's btAlignedAlloc through a counter (global; call before creating any biped). */
void nb_biped_test_count_bullet_allocs(void);
/* Bullet allocations counted since nb_biped_test_count_bullet_allocs. */
long nb_biped_test_bullet_allocs(void);
#ifdef __cplusplus
}
#endif
#endif
